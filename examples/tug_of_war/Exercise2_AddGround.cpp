// Exercise 2 (guide 2.3-2.4): display geometry on ground; the model is saved.
#include "ExampleRun.h"
#include "TugOfWarModel.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex2", "Adds display geometry to ground; writes tugOfWar_model.osim.",
                    {kModelFile}, [](const OutputFolder& out) {
                      model::Model m = createModel();
                      addGroundGeometry(m);
                      writeModel(m, out);
                      return "wrote " + out.path(kModelFile).string();
                    });
}
