# Sinew::io: OpenSim's data files without the model layer: .sto/.mot storage
# (io/*.cpp) and meshes (io/mesh). Sinew::osim (io/osim, its own CMakeLists)
# reads and writes .osim models on top of Sinew::model, which itself uses
# Sinew::io for its analyses' storages. Every .cpp/.h is picked up
# automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(io DEPENDS Sinew::engine EXCLUDE osim)

# tinyobjloader and tinyxml2 stay private to sinew_io (no Sinew header includes
# them); a static library still exports them as link dependencies, hence the
# find_dependency lines in cmake/SinewConfig.cmake.in.
find_package(tinyobjloader REQUIRED)
find_package(tinyxml2 REQUIRED)  # .vtp meshes are XML
target_link_libraries(sinew_io PRIVATE tinyobjloader::tinyobjloader_double tinyxml2::tinyxml2)

add_subdirectory(osim)
