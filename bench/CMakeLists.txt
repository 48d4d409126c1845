# sinew_bench: one Google Benchmark executable from bench/*.cpp (globbed; one
# file per area). main() comes from benchmark::benchmark_main unless a file
# defines its own. Names follow <Measure>/<model>/<engine> (see bench/README.md).
#
# When Simbody is installed, bench/simbody/**/*.cpp (the Simbody peer) is compiled
# in its own object library, as C++17 and without -DNDEBUG
# (bench/simbody/CMakeLists.txt), and sinew_bench gets SINEW_HAVE_SIMBODY=1.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Sinew: Google Benchmark not found; sinew_bench is not built")
  return()
endif()

file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT bench_sources)
  message(STATUS "Sinew: no bench/*.cpp yet; sinew_bench is not built")
  return()
endif()

add_executable(sinew_bench ${bench_sources})
target_link_libraries(sinew_bench PRIVATE Sinew::engine Sinew::model Sinew::osim
                      benchmark::benchmark_main)
# The model files that bench_osim.cpp reads.
target_compile_definitions(sinew_bench PRIVATE
  SINEW_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
sinew_warnings(sinew_bench)
sinew_use_block_mesh(sinew_bench)  # bench_tug_of_war.cpp builds the examples' model
# bench_contact.cpp: elastic foundation and Hunt-Crossley (Sinew::contact).
if(TARGET sinew_contact)
  target_link_libraries(sinew_bench PRIVATE Sinew::contact)
endif()

find_package(Simbody QUIET)
file(GLOB_RECURSE simbody_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/simbody/*.cpp")
if(Simbody_FOUND AND simbody_bench_sources)
  add_subdirectory(simbody)   # defines the object library sinew_bench_simbody
  target_link_libraries(sinew_bench PRIVATE sinew_bench_simbody)
  target_compile_definitions(sinew_bench PRIVATE SINEW_HAVE_SIMBODY=1)
elseif(NOT Simbody_FOUND)
  message(STATUS "Sinew: Simbody not found; sinew_bench runs without the Simbody peer")
endif()
