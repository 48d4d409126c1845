// Exercise 5 (guide 2.14-2.16): two Thelen2003Muscles pull the block towards the
// anchors, their excitations ramped by a PrescribedController; the muscles start in
// equilibrium. Without contact the block still falls, held up only by the muscles.
#include "ExampleRun.h"
#include "TugOfWarModel.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex5",
                    "Adds two muscles and their controller, simulates 3 s; writes the model and its states.",
                    {kModelFile, kStatesFile, kStatesDegreesFile}, [](const OutputFolder& out) {
                      model::Model m = createModel();
                      addGroundGeometry(m);
                      addBlock(m);
                      defineGravity(m);
                      addMuscles(m);
                      sinew::State initial = m.initSystem();
                      model::equilibrateMuscles(m, initial);
                      const Simulation run = simulate(m, initial, kFinalTime, kIntegratorAccuracy);
                      writeModel(m, out);
                      writeStates(m, run.states, out);
                      return "two muscles, " + describeRun(run) + ", block at " + blockPosition(m, run.final) +
                             "; wrote 3 files to " + out.dir().string();
                    });
}
