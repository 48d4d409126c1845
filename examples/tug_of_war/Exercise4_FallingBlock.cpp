// Exercise 4 (guide 2.8-2.13): gravity, then the block falls freely for 3 s (no
// contact yet: it falls through the floor, y = y0 - g t^2 / 2). The model and the
// states, in radians and in degrees, are saved.
#include "ExampleRun.h"
#include "TugOfWarModel.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex4",
                    "Simulates the falling block for 3 s; writes the model and its states (.sto, degrees .mot).",
                    {kModelFile, kStatesFile, kStatesDegreesFile}, [](const OutputFolder& out) {
                      model::Model m = createModel();
                      addGroundGeometry(m);
                      addBlock(m);
                      defineGravity(m);
                      const sinew::State initial = m.initSystem();
                      const Simulation run = simulate(m, initial, kFinalTime, kIntegratorAccuracy);
                      writeModel(m, out);
                      writeStates(m, run.states, out);
                      return "falling block, " + describeRun(run) + ", block at " + blockPosition(m, run.final) +
                             "; wrote 3 files to " + out.dir().string();
                    });
}
