# Sinew::io: OpenSim file formats (.sto/.mot storage, .osim models, meshes).
# Every .cpp/.h under io/ is picked up automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(io DEPENDS Sinew::engine Sinew::model)

# .osim XML (io/osim) and meshes (io/mesh): tinyxml2 and tinyobjloader stay
# private to sinew_io (no Sinew header includes them); a static library still
# exports them as link dependencies, hence the find_dependency lines in
# cmake/SinewConfig.cmake.in.
find_package(tinyxml2 REQUIRED)
find_package(tinyobjloader REQUIRED)
target_link_libraries(sinew_io PRIVATE tinyxml2::tinyxml2 tinyobjloader::tinyobjloader_double)
