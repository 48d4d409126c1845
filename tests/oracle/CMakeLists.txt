# sinew_oracle_tests: Sinew checked against Simbody (Debian's libsimbody-dev 3.7).
# Built only when Simbody is found (tests/CMakeLists.txt) and this folder holds
# .cpp files. Each TEST_CASE becomes a CTest test named "oracle/<test case>".
#
# Two kinds of translation unit, which must not mix:
#
#   tests/oracle/*.cpp            C++20. The TEST_CASEs: include engine/ headers
#                                 and the peer headers below; never Simbody.h.
#   tests/oracle/simbody/**/*.cpp C++17. The Simbody side: include Simbody.h,
#                                 Eigen, doctest, std; never engine/ headers.
#                                 Declare what they compute in a plain C++17 header
#                                 next to them (tests/oracle/simbody/<Name>Peer.h,
#                                 Eigen or std types only), included by both sides
#                                 as "tests/oracle/simbody/<Name>Peer.h".
#
# Why: Simbody 3.7's headers do not compile as C++20 (its index types'
# operator== become ambiguous with C++20's reversed candidates), and engine/
# headers need C++20 (std::span).
#
# Also: Debian's Simbody is built without NDEBUG and its classes change layout
# with NDEBUG, so everything in this folder is compiled without -DNDEBUG
# whatever the build type (per-directory flags below).
file(GLOB oracle_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB_RECURSE simbody_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/simbody/*.cpp")
if(NOT oracle_sources AND NOT simbody_sources)
  message(STATUS "Sinew: no tests/oracle/*.cpp yet; sinew_oracle_tests not built")
  return()
endif()

foreach(config RELEASE RELWITHDEBINFO MINSIZEREL DEBUG)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS}")

add_executable(sinew_oracle_tests ${oracle_sources} "${PROJECT_SOURCE_DIR}/tests/main.cpp")
target_link_libraries(sinew_oracle_tests PRIVATE
  Sinew::engine Sinew::model Sinew::osim doctest::doctest SimTKsimbody SimTKmath SimTKcommon)
target_compile_definitions(sinew_oracle_tests PRIVATE
  SINEW_TEST_DATA_DIR="${SINEW_TEST_DATA_DIR}"
  SINEW_COMMAND_PATH="$<TARGET_FILE:sinew>")
# Some oracle tests run the `sinew` command itself.
add_dependencies(sinew_oracle_tests sinew)
sinew_warnings(sinew_oracle_tests)

if(simbody_sources)
  # C++17 and no link to Sinew::engine (whose interface would demand C++20).
  add_library(sinew_oracle_simbody OBJECT ${simbody_sources})
  set_target_properties(sinew_oracle_simbody PROPERTIES
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(sinew_oracle_simbody PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(sinew_oracle_simbody PRIVATE
    SINEW_TEST_DATA_DIR="${SINEW_TEST_DATA_DIR}")
  target_link_libraries(sinew_oracle_simbody PRIVATE
    Eigen3::Eigen doctest::doctest SimTKsimbody SimTKmath SimTKcommon)
  sinew_warnings(sinew_oracle_simbody)
  target_link_libraries(sinew_oracle_tests PRIVATE sinew_oracle_simbody)
endif()

doctest_discover_tests(sinew_oracle_tests
  TEST_PREFIX "oracle/"
  WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
