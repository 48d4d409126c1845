# sinew_bench_simbody: the Simbody peer of sinew_bench, as an object library
# linked into sinew_bench (object files, so the BENCHMARK registrations in them
# are never dropped by the linker).
#
# These translation units are C++17 and never include engine/ headers: Simbody
# 3.7's headers do not compile as C++20, and engine/ needs C++20. Either register
# the peer's benchmarks here (names <Measure>/<model>/simbody), or declare plain
# functions in a C++17 header next to them (bench/simbody/<Name>Peer.h, Eigen or
# std types only) that bench/*.cpp calls under #if SINEW_HAVE_SIMBODY.
#
# Debian's Simbody is built without NDEBUG and its classes change layout with
# NDEBUG, so this folder is compiled without -DNDEBUG (which keeps Simbody's
# debug checks on, which makes it 2-2.5x slower than a Release build of Simbody).
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL DEBUG)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS}")

file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(sinew_bench_simbody OBJECT ${sources})
set_target_properties(sinew_bench_simbody PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(sinew_bench_simbody PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(sinew_bench_simbody PUBLIC
  Eigen3::Eigen benchmark::benchmark SimTKsimbody SimTKmath SimTKcommon)
sinew_warnings(sinew_bench_simbody)
