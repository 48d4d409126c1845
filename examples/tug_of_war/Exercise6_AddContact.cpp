// Exercise 6 (guide 2.17): contact geometry, a floor and the block's mesh, and an
// elastic foundation between them: the block now rests on the floor while the
// muscles pull it. Writes the model (with its contact mesh) and the states.
#include "ExampleRun.h"
#include "TugOfWarModel.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex6",
                    "Adds a contact floor, the block's contact mesh and an elastic foundation force, simulates "
                    "3 s; writes the model, its contact mesh and the states.",
                    {kModelFile, kBlockMeshFile, kStatesFile, kStatesDegreesFile}, [](const OutputFolder& out) {
                      model::Model m = createModel();
                      addGroundGeometry(m);
                      addBlock(m);
                      defineGravity(m);
                      addMuscles(m);
                      addContact(m);
                      sinew::State initial = m.initSystem();
                      model::equilibrateMuscles(m, initial);
                      const Simulation run = simulate(m, initial, kFinalTime, kIntegratorAccuracy);
                      writeModel(m, out);
                      writeContactMesh(kBlockMeshFile, out);
                      writeStates(m, run.states, out);
                      return "muscles and contact, " + describeRun(run) + ", block at " +
                             blockPosition(m, run.final) + "; wrote 4 files to " + out.dir().string();
                    });
}
