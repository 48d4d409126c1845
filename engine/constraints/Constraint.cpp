#include "engine/constraints/Constraint.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace sinew {

void Constraint::setNumEquations(int holonomic, int nonholonomic) {
  if (holonomic < 0 || nonholonomic < 0 || holonomic + nonholonomic > kMaxEquations) {
    std::ostringstream out;
    out << "equation counts must be within 0.." << kMaxEquations << "; got " << holonomic
        << " holonomic and " << nonholonomic << " nonholonomic";
    fail(out.str());
  }
  mp_ = holonomic;
  mv_ = nonholonomic;
}

void Constraint::bind(const MultibodyTree& tree) {
  if (bound_) fail("is already bound to a tree; a constraint belongs to one System");
  if (!tree.isFinalized()) fail("cannot bind to a tree that is not finalized");
  bodies_.clear();
  mobilities_.clear();
  bindToTree(tree);
  bound_ = true;
}

void Constraint::allocate(StateLayout& layout) {
  DiscreteVariableInfo info;
  info.name = name_ + "/enabled";
  info.invalidates = Stage::Instance;
  info.defaultValue = Vector::Constant(1, enabledByDefault_ ? 1.0 : 0.0);
  enabledVariable_ = layout.addDiscreteVariable(std::move(info));
  allocateExtra(layout);
}

bool Constraint::isEnabled(const State& s) const {
  if (enabledVariable_ < 0)
    fail("is not part of a built System; add it with System::addConstraint and build first");
  return s.getDiscreteVariable(enabledVariable_)[0] != 0.0;
}

void Constraint::setEnabled(State& s, bool enabled) const {
  if (enabledVariable_ < 0)
    fail("is not part of a built System; add it with System::addConstraint and build first");
  if (isEnabled(s) == enabled) return;
  s.updDiscreteVariable(enabledVariable_)[0] = enabled ? 1.0 : 0.0;
}

void Constraint::setEnabledByDefault(bool enabled) {
  if (enabledVariable_ >= 0)
    fail("its default cannot change once the System is built; use setEnabled(state, ...)");
  enabledByDefault_ = enabled;
}

void Constraint::calcPositionErrors(const ConstraintContext&, std::span<double> perr) const {
  std::fill(perr.begin(), perr.end(), 0.0);
}

int Constraint::addConstrainedBody(BodyIndex b) {
  const auto it = std::find(bodies_.begin(), bodies_.end(), b);
  if (it != bodies_.end()) return static_cast<int>(it - bodies_.begin());
  bodies_.push_back(b);
  return static_cast<int>(bodies_.size()) - 1;
}

int Constraint::addConstrainedMobilities(int uStart, int nu) {
  const auto it = std::find(mobilities_.begin(), mobilities_.end(), uStart);
  if (nu > 0 && it != mobilities_.end()) return static_cast<int>(it - mobilities_.begin());
  const int first = static_cast<int>(mobilities_.size());
  for (int i = 0; i < nu; ++i) mobilities_.push_back(uStart + i);
  return first;
}

void Constraint::fail(const std::string& what) const {
  throw std::invalid_argument(std::string(kindName()) + " constraint '" + name_ + "' " + what);
}

void Constraint::requireBody(const MultibodyTree& tree, BodyIndex b, const char* role) const {
  if (b.value >= 0 && b.value < tree.getNumBodies()) return;
  std::ostringstream out;
  out << "has an unknown " << role << " body index " << b.value << "; expected 0 (ground) to "
      << tree.getNumBodies() - 1;
  fail(out.str());
}

}  // namespace sinew
