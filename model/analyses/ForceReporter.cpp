#include "model/analyses/ForceReporter.h"

#include <stdexcept>

#include "model/Model.h"

namespace sinew::model {

ForceReporter::ForceReporter() : ComponentBase("ForceReporter") {
  constraintForces_ = addProperty(Property::makeBool(
      "include_constraint_forces", false, "Whether to include forces due to constraints"));
  contactPoints_ = addProperty(Property::makeBool(
      "include_contact_points", false,
      "Whether to add each contact force's contact point per geometry, after the forces (Sinew)"));
}

void ForceReporter::setUp(const State&) {
  if (getIncludeConstraintForces())
    failProperty("include_constraint_forces", "constraint forces are not reported yet; set it to false");
  const Model& m = getModel();
  recorded_.clear();
  widths_.clear();
  std::vector<std::string> labels;
  for (int i = 0; i < m.getNumForces(); ++i) {
    const Force& f = m.getForce(i);
    if (!f.getAppliesForce()) continue;
    std::vector<std::string> own = f.getRecordLabels();
    if (own.empty()) continue;
    if (f.getName().empty())
      fail("force " + std::to_string(i) + " (" + f.typeName() +
           ") has no name; name it, its columns are labelled by its name");
    recorded_.push_back(&f);
    widths_.push_back(static_cast<int>(own.size()));
    labels.insert(labels.end(), own.begin(), own.end());
  }
  contactForces_.clear();
  if (getIncludeContactPoints()) {
    for (const Force* f : recorded_) {
      const auto* contact = dynamic_cast<const ContactForce*>(f);
      if (!contact) continue;
      contactForces_.push_back(contact);
      std::vector<std::string> points = contact->getContactPointLabels();
      labels.insert(labels.end(), points.begin(), points.end());
    }
  }
  row_.reserve(labels.size());
  addStorage("ModelForces", std::move(labels), "forces");
}

void ForceReporter::record(const State& s) {
  getSystem().realize(s, Stage::Dynamics);
  row_.clear();
  for (size_t i = 0; i < recorded_.size(); ++i) {
    const size_t before = row_.size();
    recorded_[i]->getRecordValues(s, row_);
    if (row_.size() - before != size_t(widths_[i]))
      throw std::logic_error(recorded_[i]->describe() + "::getRecordValues gave " +
                             std::to_string(row_.size() - before) + " values for " +
                             std::to_string(widths_[i]) + " record labels");
  }
  for (const ContactForce* contact : contactForces_) contact->getContactPointValues(s, row_);
  appendRow(0, s.getTime(), row_);
}

}  // namespace sinew::model
