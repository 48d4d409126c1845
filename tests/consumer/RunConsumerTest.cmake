# cmake -P script behind the consumer_find_package test:
#   1. install the Sinew build tree into a fresh prefix under WORK_DIR,
#   2. configure tests/consumer against that prefix (CMAKE_PREFIX_PATH only),
#   3. check that Sinew was found there and not in the source or build tree,
#   4. build and run the consumer.
# Inputs (-D): SINEW_BUILD_DIR, SINEW_CONFIG, CONSUMER_SOURCE_DIR, WORK_DIR,
#              CXX_COMPILER, EXTRA_FLAGS (space-separated flags, such as the
#              sanitizers, that the installed libraries were compiled with).
foreach(var SINEW_BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "RunConsumerTest.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT SINEW_CONFIG)
  set(SINEW_CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${prefix}" "${build}")   # no stale headers or cache

function(run step)
  message(STATUS "consumer test: ${step}: ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test: ${step} failed (exit ${rc})")
  endif()
endfunction()

set(flags "${EXTRA_FLAGS}")

run(install "${CMAKE_COMMAND}" --install "${SINEW_BUILD_DIR}"
    --prefix "${prefix}" --config "${SINEW_CONFIG}")
run(configure "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${build}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DCMAKE_BUILD_TYPE=${SINEW_CONFIG}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_CXX_FLAGS=${flags}"
    "-DCMAKE_EXE_LINKER_FLAGS=${flags}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)

file(STRINGS "${build}/CMakeCache.txt" sinew_dir REGEX "^Sinew_DIR:")
string(REGEX REPLACE "^Sinew_DIR:[A-Z]+=" "" sinew_dir "${sinew_dir}")
file(REAL_PATH "${prefix}" real_prefix)
file(REAL_PATH "${sinew_dir}" real_sinew_dir)
string(FIND "${real_sinew_dir}/" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR
    "consumer test: Sinew was found in '${sinew_dir}'; expected under '${prefix}'")
endif()

run(build "${CMAKE_COMMAND}" --build "${build}" --config "${SINEW_CONFIG}")
if(EXISTS "${build}/${SINEW_CONFIG}/sinew_consumer")
  set(exe "${build}/${SINEW_CONFIG}/sinew_consumer")   # multi-config generators
else()
  set(exe "${build}/sinew_consumer")
endif()
run(run "${exe}")
message(STATUS "consumer test: passed")
