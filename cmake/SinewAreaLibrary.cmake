# sinew_add_area_library(<name> [DEPENDS <target>...] [EXCLUDE <subfolder>...]
#                        [HEADER_DIR <dir>])
#
# Called from <name>/CMakeLists.txt (e.g. engine/, contact/, muscle/, io/, model/).
# Defines the static library sinew_<name> with alias and export name
# Sinew::<name>, built from every .cpp under the folder (globbed with
# CONFIGURE_DEPENDS: adding a file needs no CMake edit, only a rebuild). A folder
# with no .cpp yet becomes a header-only INTERFACE library.
#
#   include path   the repository root (build) or <prefix>/include/sinew
#                  (install), so sources and users write "engine/spatial/Rotation.h"
#   links          Eigen3::Eigen and the DEPENDS targets, PUBLIC
#   installs       the library into the SinewTargets export set, and every .h
#                  under the folder to <prefix>/include/sinew/<name>/...
#
# EXCLUDE leaves subfolders out (they hold another library, e.g. io/osim is
# Sinew::osim); HEADER_DIR is the include prefix when it is not <name> (the
# headers of io/osim install to include/sinew/io/osim).
#
# A DEPENDS target from another package (fcl, tinyxml2::tinyxml2) also needs a
# find_dependency() line in cmake/SinewConfig.cmake.in.
function(sinew_add_area_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "HEADER_DIR" "DEPENDS;EXCLUDE")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR
      "sinew_add_area_library(${name}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}'; "
      "expected sinew_add_area_library(<name> [DEPENDS <target>...] [EXCLUDE <dir>...] "
      "[HEADER_DIR <dir>])")
  endif()

  set(target sinew_${name})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  set(header_excludes "")
  foreach(excluded IN LISTS ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${excluded}/")
    list(APPEND header_excludes PATTERN "${excluded}" EXCLUDE)
  endforeach()
  set(header_dir "${name}")
  if(ARG_HEADER_DIR)
    set(header_dir "${ARG_HEADER_DIR}")
  endif()

  if(sources)
    add_library(${target} STATIC ${sources})
    set(scope PUBLIC)
    sinew_warnings(${target})
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(Sinew::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})

  target_include_directories(${target} ${scope}
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sinew>")
  target_compile_features(${target} ${scope} cxx_std_20)
  target_link_libraries(${target} ${scope} Eigen3::Eigen ${ARG_DEPENDS})

  install(TARGETS ${target}
          EXPORT SinewTargets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/sinew/${header_dir}"
          FILES_MATCHING PATTERN "*.h" ${header_excludes})
endfunction()
