#include "engine/constraints/CoordinateClamp.h"

#include <cmath>
#include <sstream>

namespace sinew {

CoordinateClamp::CoordinateClamp(std::string name, BodyIndex body, int whichQ, double min,
                                 double max, bool clampedByDefault)
    : Constraint(std::move(name)), body_(body), whichQ_(whichQ), min_(min), max_(max) {
  setEnabledByDefault(clampedByDefault);
  if (!(min <= max) || std::isnan(min) || std::isnan(max)) {
    std::ostringstream out;
    out << "needs min <= max; got min " << min << ", max " << max;
    fail(out.str());
  }
}

void CoordinateClamp::bindToTree(const MultibodyTree& tree) {
  coordinate_ = bindCoordinate(tree, body_, whichQ_, getName(), kindName());
}

bool CoordinateClamp::clampQ(const ConstraintContext&, Vector& q) const {
  double& value = q[coordinate_.qIndex];
  const double clipped = std::min(std::max(value, min_), max_);
  if (clipped == value) return false;
  value = clipped;
  return true;
}

bool CoordinateClamp::clampU(const ConstraintContext& c, Vector& u) const {
  const double value = coordinateValue(c, coordinate_);
  if (value > min_ && value < max_) return false;
  const double rate = coordinateRate(c, coordinate_, std::span<const double>(u.data(), u.size()));
  const bool outward = (value >= max_ && rate > 0) || (value <= min_ && rate < 0);
  if (!outward) return false;
  double row[kMaxMobilities];
  coordinateNRow(c, coordinate_, row);
  double norm2 = 0;
  for (int k = 0; k < coordinate_.nu; ++k) norm2 += row[k] * row[k];
  if (norm2 == 0) return false;
  for (int k = 0; k < coordinate_.nu; ++k) u[coordinate_.uStart + k] -= row[k] * rate / norm2;
  return true;
}

}  // namespace sinew
