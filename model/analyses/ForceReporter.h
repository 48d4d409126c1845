#pragma once
// ForceReporter (OpenSim's ForceReporter analysis): every applied force's record
// values (Force::getRecordLabels/getRecordValues; model/Forces.h lists the columns:
// body forces and points, generalized forces, a muscle's tendon force, an
// actuator's actuation), in force order. Gravity is not a model force and is not
// reported (as OpenSim). Property include_constraint_forces (false; true is
// refused: constraint forces are not reported yet). Property include_contact_points
// (false; Sinew's own): true appends every contact force's contact points
// (model/Contact.h) after the forces' columns. Table (storage name / file suffix):
// ModelForces / forces; SI units.
#include "model/analyses/Analysis.h"

namespace sinew::model {

class Force;
class ContactForce;

class ForceReporter final : public ComponentBase<ForceReporter, Analysis> {
 public:
  ForceReporter();
  const char* typeName() const override { return "ForceReporter"; }
  bool getIncludeConstraintForces() const { return getBool(constraintForces_); }
  void setIncludeConstraintForces(bool include) { setBool(constraintForces_, include); }
  bool getIncludeContactPoints() const { return getBool(contactPoints_); }
  void setIncludeContactPoints(bool include) { setBool(contactPoints_, include); }
  /// The table (after begin()).
  const Storage& getForceStorage() const { return getStorage(0); }

 protected:
  void setUp(const State& s) override;
  void record(const State& s) override;

 private:
  int constraintForces_, contactPoints_;
  std::vector<const Force*> recorded_;  // of this run
  std::vector<const ContactForce*> contactForces_;
  std::vector<int> widths_;             // columns per recorded force
  std::vector<double> row_;
};

}  // namespace sinew::model
