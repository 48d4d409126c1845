# tug_of_war_ex1 ... ex7 and tug_of_war (exercise 8, the complete program): the
# OpenSim Developer's Guide's chapter-2 tug-of-war, one program per exercise, each
# building on the previous ones (TugOfWarModel.h). Run with --out DIR (default:
# the current folder).

# The block's contact mesh is compiled in (BlockMeshData.h, sinew_use_block_mesh),
# so the programs run from anywhere; they write a copy of it beside the model file.

set(tug_of_war_exercises
  tug_of_war_ex1 Exercise1_CreateModel
  tug_of_war_ex2 Exercise2_AddGround
  tug_of_war_ex3 Exercise3_AddBlockBody
  tug_of_war_ex4 Exercise4_FallingBlock
  tug_of_war_ex5 Exercise5_AddMuscles
  tug_of_war_ex6 Exercise6_AddContact
  tug_of_war_ex7 Exercise7_AddPrescribedForce
  tug_of_war     TugOfWar_Complete)
while(tug_of_war_exercises)
  list(POP_FRONT tug_of_war_exercises program source)
  add_executable(${program} ${source}.cpp)
  sinew_use_block_mesh(${program})
  target_link_libraries(${program} PRIVATE Sinew::model Sinew::osim)
  sinew_warnings(${program})
endwhile()
