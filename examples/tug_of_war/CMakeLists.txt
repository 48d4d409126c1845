# tug_of_war_ex1 ... ex7 (no ex6 yet): the OpenSim Developer's Guide's chapter-2
# tug-of-war, one program per exercise, each building on the previous ones
# (TugOfWarModel.h). Run with --out DIR (default: the current folder).
set(tug_of_war_exercises
  1 Exercise1_CreateModel
  2 Exercise2_AddGround
  3 Exercise3_AddBlockBody
  4 Exercise4_FallingBlock
  5 Exercise5_AddMuscles
  7 Exercise7_AddPrescribedForce)
while(tug_of_war_exercises)
  list(POP_FRONT tug_of_war_exercises number source)
  add_executable(tug_of_war_ex${number} ${source}.cpp)
  target_link_libraries(tug_of_war_ex${number} PRIVATE Sinew::model Sinew::osim)
  sinew_warnings(tug_of_war_ex${number})
endwhile()
