# Sinew::io: OpenSim's data files without the model layer: .sto/.mot storage
# (io/*.cpp) and meshes (io/mesh). Sinew::osim (io/osim, its own CMakeLists)
# reads and writes .osim models on top of Sinew::model, which itself uses
# Sinew::io for its analyses' storages. Every .cpp/.h is picked up
# automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(io DEPENDS Sinew::engine EXCLUDE osim)

# tinyobjloader stays private to sinew_io (no Sinew header includes it); a
# static library still exports it as a link dependency, hence the
# find_dependency line in cmake/SinewConfig.cmake.in.
find_package(tinyobjloader REQUIRED)
target_link_libraries(sinew_io PRIVATE tinyobjloader::tinyobjloader_double)

add_subdirectory(osim)
