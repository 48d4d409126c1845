# Sinew::muscle: muscle paths (and later muscle models). Every .cpp/.h under
# muscle/ is picked up automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(muscle DEPENDS Sinew::engine)
