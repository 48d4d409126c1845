// Exercise 8 (guide 2.20), the complete tug-of-war: the block, gravity, two muscles
// and their controller, contact with the floor, the prescribed push and a
// constraint, simulated over 3 s at accuracy 1e-6 with the muscles equilibrated
// first. By default the model is OpenSim 4.5's TugOfWar_Complete (a
// ConstantDistanceConstraint, blockMesh.obj, 4.5's muscle and contact parameters),
// so that the files it writes line up, column by column, with OpenSim's reference
// states and forces; --guide builds the guide's text instead (TugOfWarModel.h).
// Writes the model, its contact mesh, the states (radians and degrees) and the
// forces into --out DIR.
#include "ExampleRun.h"
#include "TugOfWarModel.h"
#include "model/analyses/ForceReporter.h"

using namespace sinew::examples::tug_of_war;

namespace {

std::vector<std::string> outputs(Variant variant) {
  return {kModelFile, variant == Variant::Guide ? kGuideBlockMeshFile : kBlockMeshFile, kStatesFile,
          kStatesDegreesFile, kForcesFile};
}

std::string runComplete(const OutputFolder& out, Variant variant) {
  model::Model m = buildExerciseModel(8, variant);
  auto& reporter = m.addAnalysis(std::make_unique<model::ForceReporter>());
  sinew::State initial = m.initSystem();
  model::equilibrateMuscles(m, initial);
  const Simulation run = simulate(m, initial, kFinalTime, kCompleteAccuracy);
  writeModel(m, out);
  writeContactMesh(variant == Variant::Guide ? kGuideBlockMeshFile : kBlockMeshFile, out);
  writeStates(m, run.states, out);
  reporter.getForceStorage().write(out.path(kForcesFile), out.mode());
  return std::string(variant == Variant::Guide ? "the guide's" : "OpenSim 4.5's") + " complete tug-of-war, " +
         describeRun(run) + ", block at " + blockPosition(m, run.final) + "; wrote 5 files to " +
         out.dir().string();
}

}  // namespace

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war",
                    "The guide's complete tug-of-war (exercise 8): muscles, contact, a prescribed force and a "
                    "constraint, 3 s at accuracy 1e-6; writes the model, its contact mesh, the states and the "
                    "forces. --guide: the guide's (OpenSim 2.0) variant instead of OpenSim 4.5's.",
                    outputs, runComplete, true);
}
