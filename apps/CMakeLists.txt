# apps/: the `sinew` command (info, simulate, convert, muscles on .osim files).
# The command-line parsing is a small internal library so tests/apps can check it.
add_library(sinew_cli STATIC sinew/CommandLine.cpp)
target_include_directories(sinew_cli PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_features(sinew_cli PUBLIC cxx_std_20)
sinew_warnings(sinew_cli)

# The command itself needs the modeling layer and the .osim reader.
if(NOT TARGET sinew_model)
  return()
endif()
file(GLOB sinew_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sinew/*.cpp")
list(REMOVE_ITEM sinew_sources "${CMAKE_CURRENT_SOURCE_DIR}/sinew/CommandLine.cpp")
add_executable(sinew ${sinew_sources})
target_link_libraries(sinew PRIVATE sinew_cli Sinew::osim Sinew::model Sinew::engine)
sinew_warnings(sinew)
install(TARGETS sinew RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
