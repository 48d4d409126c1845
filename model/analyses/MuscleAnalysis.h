#pragma once
// MuscleAnalysis (OpenSim's MuscleAnalysis): per muscle, its lengths, velocities,
// forces and powers, and its moment arms and moments about coordinates. Properties
// (OpenSim's names and defaults):
//   muscle_list                 ("all": every muscle that applies force; or names)
//   moment_arm_coordinate_list  ("all": every coordinate; or names)
//   compute_moments             (true: the MomentArm_ and Moment_ tables)
// An unknown name in either list is an error naming it and listing the model's
// muscles or coordinates (OpenSim drops it with a warning).
//
// Tables (storage name = file suffix, so printResults writes e.g.
// arm26_MuscleAnalysis_FiberLength.sto), one column per muscle, in this order:
//   PennationAngle, Length (path), FiberLength, NormalizedFiberLength, TendonLength,
//   FiberVelocity, NormFiberVelocity (v / (Vmax lo)), PennationAngularVelocity,
//   TendonForce (the actuator force), FiberForce, ActiveFiberForce, PassiveFiberForce,
//   ActiveFiberForceAlongTendon, PassiveFiberForceAlongTendon (times cos(phi)),
//   FiberActivePower (-F_active vM), FiberPassivePower (-F_passive vM), TendonPower
//   (-F_T vT), MuscleActuatorPower (-F_T dL/dt: the power delivered to the model);
// then with compute_moments, per listed coordinate c: MomentArm_<c> (-dL/dq: m, or
// m/rad) and Moment_<c> (moment arm x tendon force: N m, or N).
// Units: SI. PennationAngle and PennationAngularVelocity are in degrees (deg/s)
// when in_degrees, and those two tables' headers say inDegrees=yes; every other
// table is in SI units, inDegrees=no. (OpenSim 4.5 records the pennation angle in
// radians whatever in_degrees says.)
#include <string>
#include <vector>

#include "model/analyses/Analysis.h"

namespace sinew::model {

class Coordinate;
class Muscle;

class MuscleAnalysis final : public ComponentBase<MuscleAnalysis, Analysis> {
 public:
  MuscleAnalysis();
  const char* typeName() const override { return "MuscleAnalysis"; }

  void setMuscles(std::vector<std::string> names) { setStringList(muscles_, std::move(names)); }
  const std::vector<std::string>& getMuscles() const { return getStringList(muscles_); }
  void setCoordinates(std::vector<std::string> names) { setStringList(coordinates_, std::move(names)); }
  const std::vector<std::string>& getCoordinates() const { return getStringList(coordinates_); }
  bool getComputeMoments() const { return getBool(computeMoments_); }
  void setComputeMoments(bool compute) { setBool(computeMoments_, compute); }

  /// The names of the per-muscle tables, in storage order (before the moment arms).
  static std::vector<std::string> getQuantityNames();

 protected:
  void setUp(const State& s) override;
  void record(const State& s) override;

 private:
  void resolveMuscles();
  void resolveCoordinates();

  int muscles_, coordinates_, computeMoments_;
  std::vector<const Muscle*> recorded_;          // of this run
  std::vector<const Coordinate*> momentAbout_;   // of this run (empty without compute_moments)
  std::vector<double> values_;                   // [quantity][muscle], one record
  std::vector<double> momentArms_, moments_;     // [muscle]
};

}  // namespace sinew::model
