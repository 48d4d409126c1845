#pragma once
// Slider: translation along the common X axis of F and M.
//   q = [x]     displacement of Mo along Fx (m)
//   u = [xdot]  (u = qdot)
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct SliderMobilizer : QDotEqualsU<1> {
  static constexpr int kNq = 1;
  static constexpr int kNu = 1;
  int nq() const { return 1; }
  int nu() const { return 1; }
  static const char* kindName() { return "Slider"; }

  Transform calcX_FM(const double* q) const { return Transform(Vec3(q[0], 0, 0)); }
  void calcH_FM(const double*, JointMatrix<1>& H_FM) const { H_FM << 0, 0, 0, 1, 0, 0; }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }

  // Fast paths used by the position pass (same results as the general ones).
  Transform calcX_GM(const Transform& X_GF, const double* q) const {
    return Transform(X_GF.R(), X_GF.p() + q[0] * X_GF.R().matrix().col(0));
  }
  void calcH_FM_InG(const Mat33& R_GF, JointMatrix<1>& H) const {
    H << Vec3::Zero(), R_GF.col(0);
  }
};

}  // namespace sinew
