#pragma once
// The ModelSpec of a built System's tree, so that any built model (an .osim file
// through the modeling layer, say) can be rebuilt in Simbody by toPeerModel():
// bodies in tree order (tree body i is spec body i), their frames, mass properties
// and mobilizers, and the FunctionBased axes as the mobilizers hold them.
#include <variant>
#include <vector>

#include "tests/models/TestModels.h"

namespace sinew::testing {

struct BuiltSystemSpec {
  ModelSpec spec;
  std::vector<FunctionBasedAxesSpec> functionBasedAxes;
};

inline BuiltSystemSpec specOfBuiltSystem(const System& system, const Vec3& gravity) {
  const MultibodyTree& tree = system.getTree();
  BuiltSystemSpec out;
  out.spec.gravity = gravity;
  for (int i = 1; i < tree.getNumBodies(); ++i) {
    const Body& body = tree.getBody(BodyIndex(i));
    out.spec.bodies.push_back(
        {body.name, int(body.parent), body.mobilizer, body.X_PF, body.X_BM, body.massProperties});
    if (const auto* m = std::get_if<FunctionBasedMobilizer>(&body.mobilizer)) {
      FunctionBasedAxesSpec axes;
      axes.body = i;
      axes.numCoordinates = m->nq();
      for (int a = 0; a < FunctionBasedMobilizer::kNumAxes; ++a) axes.axes[a] = m->getAxis(a);
      out.functionBasedAxes.push_back(std::move(axes));
    }
  }
  return out;
}

}  // namespace sinew::testing
