# Tests: doctest suites registered with CTest, one CTest test per TEST_CASE.
#
#   sinew_engine_tests     tests/main.cpp + every tests/engine/**/*.cpp (globbed)
#   sinew_oracle_tests     tests/oracle/*.cpp against Simbody (tests/oracle/CMakeLists.txt)
#   consumer_find_package  installs this build and builds tests/consumer against it
#
# Test files need no CMake edit: add tests/engine/<folder>/<Name>Test.cpp and rebuild.
# Test data lives in tests/data; sources find it through SINEW_TEST_DATA_DIR.
find_package(doctest REQUIRED)
include(doctest)   # doctest_discover_tests(), shipped with the doctest package

set(SINEW_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")

# sinew_add_test_suite(<area>): executable sinew_<area>_tests from tests/main.cpp
# and tests/<area>/**/*.cpp, linked to Sinew::<area>. An executable with no test
# case yet is fine: discovery then registers no test.
function(sinew_add_test_suite area)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp")
  set(target sinew_${area}_tests)
  add_executable(${target} main.cpp ${sources})
  target_link_libraries(${target} PRIVATE Sinew::${area} doctest::doctest)
  target_compile_definitions(${target} PRIVATE
    SINEW_TEST_DATA_DIR="${SINEW_TEST_DATA_DIR}")
  sinew_warnings(${target})
  doctest_discover_tests(${target}
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
endfunction()

# One suite per area library that exists (engine today).
foreach(area IN LISTS SINEW_AREAS)
  if(TARGET sinew_${area})
    sinew_add_test_suite(${area})
  endif()
endforeach()

# The io suite also covers .osim (Sinew::osim lives in io/osim).
if(TARGET sinew_osim)
  target_link_libraries(sinew_io_tests PRIVATE Sinew::osim)
endif()
# tests/io/test_TugOfWarExamples.cpp runs the tug-of-war examples (examples/tug_of_war)
# as processes; the definition is on that file only. It and the model tests build
# the examples' models (TugOfWarModel.h).
if(TARGET sinew_io_tests)
  sinew_use_block_mesh(sinew_io_tests)
endif()
if(SINEW_BUILD_EXAMPLES AND TARGET sinew_io_tests)
  set(tug_of_war_programs tug_of_war_ex1 tug_of_war_ex2 tug_of_war_ex3 tug_of_war_ex4
                          tug_of_war_ex5 tug_of_war_ex6 tug_of_war_ex7 tug_of_war)
  add_dependencies(sinew_io_tests ${tug_of_war_programs})
  set_source_files_properties(io/test_TugOfWarExamples.cpp PROPERTIES COMPILE_DEFINITIONS
    "SINEW_TUG_OF_WAR_BIN_DIR=\"$<TARGET_FILE_DIR:tug_of_war_ex1>\"")
endif()

# The `sinew` command: its argument parsing (apps/sinew/CommandLine.h) and the
# command as a process.
file(GLOB apps_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp")
add_executable(sinew_apps_tests main.cpp ${apps_test_sources})
target_link_libraries(sinew_apps_tests PRIVATE sinew_cli doctest::doctest)
sinew_warnings(sinew_apps_tests)
# test_SinewCommand.cpp runs the command itself on the models of tests/data.
add_dependencies(sinew_apps_tests sinew)
target_compile_definitions(sinew_apps_tests PRIVATE
  SINEW_TEST_DATA_DIR="${SINEW_TEST_DATA_DIR}"
  SINEW_COMMAND_PATH="$<TARGET_FILE:sinew>")
doctest_discover_tests(sinew_apps_tests WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")

# Oracle tests against Simbody, when Simbody is installed.
find_package(Simbody QUIET)
if(Simbody_FOUND)
  add_subdirectory(oracle)
else()
  message(STATUS "Sinew: Simbody not found; oracle tests (tests/oracle) are not built")
endif()

# The installed package works for an outside project: find_package(Sinew) and
# link Sinew::engine. Needs the libraries built, which they are when ctest runs.
string(REPLACE ";" " " consumer_flags "${SINEW_EXTRA_FLAGS}")
add_test(NAME consumer_find_package
  COMMAND "${CMAKE_COMMAND}"
    "-DSINEW_BUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSINEW_CONFIG=$<CONFIG>"
    "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DEXTRA_FLAGS=${consumer_flags}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/RunConsumerTest.cmake")
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600)
