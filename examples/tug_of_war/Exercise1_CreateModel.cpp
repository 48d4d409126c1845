// Exercise 1 of the OpenSim Developer's Guide, chapter 2 (2.2): create the model
// and name it. As in the guide, nothing is written yet.
#include "ExampleRun.h"
#include "TugOfWarModel.h"

using namespace sinew::examples::tug_of_war;

int main(int argc, char** argv) {
  return runExample(argc, argv, "tug_of_war_ex1", "Creates the tug-of-war model (empty); writes no file.", {},
                    [](const OutputFolder&) {
                      const model::Model m = createModel();
                      return "created model '" + m.getName() + "' (" + std::to_string(m.getNumBodies()) +
                             " bodies); no file written";
                    });
}
