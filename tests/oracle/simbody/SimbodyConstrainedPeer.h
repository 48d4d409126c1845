#pragma once
// Constraints on a PeerModel, for the constrained-dynamics oracle: a plain
// description (PeerConstraint, Eigen and std types only) and
// SimbodyConstrainedModel, which builds the model and its constraints in
// Simbody 3.7 and answers constrained forward dynamics in Sinew's u layout.
// C++17 and free of Simbody types, like SimbodyModelPeer.h.
//
// Bodies are numbered as in PeerModel (0 = ground, else 1-based). Coordinates
// (CoordinateCoupler, PrescribedMotion) must be on kinds whose q Simbody and
// Sinew number alike (not the Ball family's orientation).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tests/oracle/simbody/SimbodyModelPeer.h"

namespace sinew::oracle {

enum class PeerConstraintKind {
  Ball,               ///< body1/point1, body2/point2
  Weld,               ///< body1/frame1, body2/frame2
  PointInPlane,       ///< plane body1 (normal `direction`, height `value`), follower body2/point2
  PointOnLine,        ///< line body1 (`direction` through point1), follower body2/point2
  Rod,                ///< body1/point1, body2/point2, length `value`
  NoSlip1D,           ///< case body1 (point1, `direction`), moving bodies body2, body3
  ConstantSpeed,      ///< body1's u `which` held at `value`
  CoordinateCoupler,  ///< q(coordinate last) = function(the other coordinates)
  PrescribedMotion,   ///< body1's q `which` = function(t)
};

struct PeerConstraint {
  PeerConstraintKind kind = PeerConstraintKind::Ball;
  int body1 = 0, body2 = 0, body3 = 0;
  Eigen::Vector3d point1 = Eigen::Vector3d::Zero(), point2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  PeerFrame frame1, frame2;
  double value = 0;
  int which = 0;
  /// CoordinateCoupler: (body, q index within the body) pairs, the dependent one last.
  std::vector<int> coordinateBodies, coordinateQs;
  std::shared_ptr<const PeerFunction> function;
};

class SimbodyConstrainedModel {
 public:
  SimbodyConstrainedModel(const PeerModel& model, const std::vector<PeerConstraint>& constraints);
  ~SimbodyConstrainedModel();
  SimbodyConstrainedModel(const SimbodyConstrainedModel&) = delete;
  SimbodyConstrainedModel& operator=(const SimbodyConstrainedModel&) = delete;

  /// Constrained forward dynamics (realize Acceleration) at Sinew's (t, q, u);
  /// udot in Sinew's layout.
  Eigen::VectorXd calcUDot(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u);

 private:
  std::unique_ptr<SimbodyModel> model_;
};

}  // namespace sinew::oracle
