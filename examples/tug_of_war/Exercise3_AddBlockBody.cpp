// Exercise 3 (guide 2.5-2.7): the block on a FreeJoint, its six coordinates named
// and ranged; the model is saved.
#include "ExampleRun.h"
#include "TugOfWarModel.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex3",
                    "Adds the block on a FreeJoint; writes tugOfWar_model.osim.", {kModelFile},
                    [](const OutputFolder& out) {
                      model::Model m = createModel();
                      addGroundGeometry(m);
                      addBlock(m);
                      m.initSystem();  // validates the model before it is saved
                      writeModel(m, out);
                      return "block on joint '" + std::string(kBlockJointName) + "' with " +
                             std::to_string(m.getNumCoordinates()) + " coordinates; wrote " +
                             out.path(kModelFile).string();
                    });
}
