# Sinew::osim: .osim models (XML with line numbers, the legacy upgrader, the
# checker, the reader and writer) and external loads. tinyxml2 stays private
# (see io/CMakeLists.txt on link dependencies).
sinew_add_area_library(osim DEPENDS Sinew::io Sinew::model HEADER_DIR io/osim)
find_package(tinyxml2 REQUIRED)
target_link_libraries(sinew_osim PRIVATE tinyxml2::tinyxml2)
