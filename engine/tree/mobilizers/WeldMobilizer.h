#pragma once
// Weld: no mobilities; M is fixed at F (X_FM = identity). q: none. u: none.
#include "engine/tree/mobilizers/MobilizerCommon.h"

namespace sinew {

struct WeldMobilizer : QDotEqualsU<0> {
  static constexpr int kNq = 0;
  static constexpr int kNu = 0;
  int nq() const { return 0; }
  int nu() const { return 0; }
  static const char* kindName() { return "Weld"; }

  Transform calcX_FM(const double*) const { return Transform(); }
  void calcH_FM(const double*, JointMatrix<0>&) const {}
  SpatialVec calcHDotU_FM(const double*, const double*) const { return SpatialVec::Zero(); }
};

}  // namespace sinew
