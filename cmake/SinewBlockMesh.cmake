# sinew_use_block_mesh(<target>): gives <target> the generated header
# BlockMeshData.h, the text of examples/tug_of_war/blockMesh.obj compiled in
# (the tug-of-war programs, their tests and benchmarks include TugOfWarModel.h,
# which includes it), so they run from any folder.
function(sinew_use_block_mesh target)
  set(generated "${PROJECT_BINARY_DIR}/generated/tug_of_war")
  set(source "${PROJECT_SOURCE_DIR}/examples/tug_of_war/blockMesh.obj")
  if(NOT EXISTS "${generated}/BlockMeshData.h" OR "${source}" IS_NEWER_THAN "${generated}/BlockMeshData.h")
    file(READ "${source}" SINEW_BLOCK_MESH_OBJ)
    configure_file("${PROJECT_SOURCE_DIR}/examples/tug_of_war/BlockMeshData.h.in"
                   "${generated}/BlockMeshData.h" @ONLY)
  endif()
  set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
  target_include_directories(${target} PRIVATE "${generated}")
endfunction()
