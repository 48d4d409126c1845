# Sinew::engine: spatial algebra, tree, state, algorithms, forces, integrators, math.
# Every .cpp/.h under engine/ is picked up automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(engine)
