# Sinew::contact: contact geometry (half-space, sphere, triangle mesh) and the
# elastic-foundation and Hunt-Crossley force elements. Every .cpp/.h under
# contact/ is picked up automatically (cmake/SinewAreaLibrary.cmake).
sinew_add_area_library(contact DEPENDS Sinew::engine Sinew::io)

# FCL (the mesh BVH and the mesh-mesh triangle-pair query) stays private: only
# contact/fcl/*.cpp include FCL headers, and no Sinew header does. A static
# library still exports it as a link dependency, hence the find_dependency line
# in cmake/SinewConfig.cmake.in.
find_package(fcl REQUIRED)
target_link_libraries(sinew_contact PRIVATE fcl)

# Debian's libfcl is built with 16-byte Eigen alignment (SSE2). With
# SINEW_NATIVE (-march=native: AVX/AVX-512 here) FCL's Eigen members would change
# size and alignment in our translation units, so the FCL-facing ones are
# compiled without AVX; their interface (contact/fcl/MeshBvh.h) passes only
# Vec3, Mat33, ints and doubles, whose layout does not depend on it.
if(SINEW_NATIVE)
  file(GLOB fcl_facing_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fcl/*.cpp")
  set_source_files_properties(${fcl_facing_sources} PROPERTIES
    COMPILE_OPTIONS "-mno-avx;-mno-avx2;-mno-avx512f"
    COMPILE_DEFINITIONS "EIGEN_MAX_ALIGN_BYTES=16")
endif()
