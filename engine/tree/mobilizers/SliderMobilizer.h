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
  Transform calcX_GM(const Rotation& R_GF, const Vec3& p_GF, const double* q) const {
    return Transform(R_GF, p_GF + q[0] * R_GF.matrix().col(0));
  }
  void calcH_FM_InG(const Mat33& R_GF, Matrix6x6& H_G) const {
    H_G.col(0).head<3>().setZero();
    H_G.col(0).tail<3>() = R_GF.col(0);
  }
};

}  // namespace sinew
