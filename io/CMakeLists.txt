# Sinew::io: OpenSim file formats (.sto/.mot storage now; .osim and meshes later).
# Every .cpp/.h under io/ is picked up automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(io DEPENDS Sinew::engine)
