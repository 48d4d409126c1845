# Sinew::model: the OpenSim-style modeling layer (components with reflective
# properties, a registry of types, and Model::initSystem() building an engine
# System). Every .cpp/.h under model/ is picked up automatically.
sinew_add_area_library(model DEPENDS Sinew::engine Sinew::muscle Sinew::contact Sinew::io)
