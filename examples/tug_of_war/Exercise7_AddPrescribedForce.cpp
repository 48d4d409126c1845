// Exercise 7 (guide 2.18-2.19): a prescribed force pushes the block along x, and a
// ForceReporter records every force of the run. Writes the model (with its contact
// mesh), the states and the forces.
#include "ExampleRun.h"
#include "TugOfWarModel.h"
#include "model/analyses/ForceReporter.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex7",
                    "Adds the prescribed force and a ForceReporter, simulates 3 s; writes the model, its contact "
                    "mesh, the states and the forces.",
                    {kModelFile, kBlockMeshFile, kStatesFile, kStatesDegreesFile, kForcesFile},
                    [](const OutputFolder& out) {
                      model::Model m = createModel();
                      addGroundGeometry(m);
                      addBlock(m);
                      defineGravity(m);
                      addMuscles(m);
                      addContact(m);
                      addPrescribedForce(m);
                      auto& reporter = m.addAnalysis(std::make_unique<model::ForceReporter>());
                      sinew::State initial = m.initSystem();
                      model::equilibrateMuscles(m, initial);
                      const Simulation run = simulate(m, initial, kFinalTime, kIntegratorAccuracy);
                      writeModel(m, out);
                      writeContactMesh(kBlockMeshFile, out);
                      writeStates(m, run.states, out);
                      reporter.getForceStorage().write(out.path(kForcesFile), out.mode());
                      return "muscles, contact and prescribed force, " + describeRun(run) + ", block at " +
                             blockPosition(m, run.final) + "; wrote 5 files to " + out.dir().string();
                    });
}
