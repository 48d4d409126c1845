#pragma once
// Translation (Cartesian): three translations along F's axes; no rotation.
//   q = [x y z]  position p_FM of Mo in F (m)
//   u = qdot     (v_FMo expressed in F)
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct TranslationMobilizer : QDotEqualsU<3> {
  static constexpr int kNq = 3;
  static constexpr int kNu = 3;
  int nq() const { return 3; }
  int nu() const { return 3; }
  static const char* kindName() { return "Translation"; }

  Transform calcX_FM(const double* q) const { return Transform(Vec3(q[0], q[1], q[2])); }
  void calcH_FM(const double*, JointMatrix<3>& H_FM) const {
    H_FM.setZero();
    H_FM.bottomRows<3>().setIdentity();
  }
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }
};

}  // namespace sinew
