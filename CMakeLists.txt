# Sinew: an O(n) articulated-body multibody engine on Eigen.
#
# Layout of the build: one static library per area (engine now; contact, muscle,
# io and model later), each built by sinew_add_area_library() from a 3-line
# <area>/CMakeLists.txt that globs its sources, so adding a .cpp or .h file never
# needs a CMake edit. See README.md for the options and targets.
cmake_minimum_required(VERSION 3.21)
project(Sinew VERSION 0.1.0 LANGUAGES CXX)

# --- Build type: Release unless the user chose one --------------------------
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "Sinew: no CMAKE_BUILD_TYPE given, using Release")
  set(CMAKE_BUILD_TYPE Release CACHE STRING
      "Build type: Debug, Release, RelWithDebInfo or MinSizeRel" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS
               Debug Release RelWithDebInfo MinSizeRel)
endif()

# --- Language ---------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  # All executables (tests, bench, examples) land in build/bin.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()

# --- Options ----------------------------------------------------------------
option(SINEW_NATIVE "Compile with -march=native (not portable; local benchmarking only)" OFF)
option(SINEW_SANITIZE "Compile and link with AddressSanitizer and UBSan" OFF)
option(SINEW_WERROR "Treat warnings as errors in Sinew's own targets (not with SINEW_SANITIZE)" ON)
option(SINEW_BUILD_TESTS "Build the doctest suites and register them with CTest" ON)
option(SINEW_BUILD_BENCH "Build sinew_bench (needs Google Benchmark)" ON)
option(SINEW_BUILD_EXAMPLES "Build the examples" ON)

# Flags that change code generation apply to every target of this build
# (libraries, tests, bench, examples) so that all objects agree on Eigen's
# alignment and on the sanitizer runtime. SINEW_EXTRA_FLAGS is also handed to
# the consumer test so that it can link the installed libraries.
set(SINEW_EXTRA_FLAGS "")
if(SINEW_NATIVE)
  list(APPEND SINEW_EXTRA_FLAGS -march=native)
endif()
if(SINEW_SANITIZE)
  list(APPEND SINEW_EXTRA_FLAGS
       -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
endif()
add_compile_options(${SINEW_EXTRA_FLAGS})
if(SINEW_SANITIZE)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# --- Dependencies and helpers -----------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(SinewWarnings)      # sinew_warnings(target)
include(SinewAreaLibrary)   # sinew_add_area_library(name [DEPENDS ...])
include(SinewBlockMesh)     # sinew_use_block_mesh(target): the tug-of-war mesh compiled in

# --- Libraries: one folder per area, added once it has a CMakeLists.txt -----
set(SINEW_AREAS engine contact muscle io model)
foreach(area IN LISTS SINEW_AREAS)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

# --- The `sinew` command -----------------------------------------------------
add_subdirectory(apps)

# --- Tests, benchmarks, examples --------------------------------------------
if(SINEW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINEW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SINEW_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# --- Install: headers and libraries come from sinew_add_area_library() ------
include(CMakePackageConfigHelpers)
set(SINEW_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Sinew")

install(EXPORT SinewTargets
        NAMESPACE Sinew::
        FILE SinewTargets.cmake
        DESTINATION "${SINEW_CMAKE_INSTALL_DIR}")
configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/SinewConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/SinewConfig.cmake"
  INSTALL_DESTINATION "${SINEW_CMAKE_INSTALL_DIR}")
# 0.x: a consumer asking for 0.1 accepts 0.1.z only.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/SinewConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/SinewConfig.cmake"
              "${PROJECT_BINARY_DIR}/SinewConfigVersion.cmake"
        DESTINATION "${SINEW_CMAKE_INSTALL_DIR}")
