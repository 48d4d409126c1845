#pragma once
// Thelen 2003 test muscles: the 4.x and <= 2.4 defaults and two Arm26 muscles
// (arm26.osim of opensim-models: TRIlong and BIClong, with the file's 2.x-style
// curve parameters e0T 0.033, gamma 0.5, kPE 4, Af 0.3, Flen 1.8, tau 0.01/0.04).
#include <string>
#include <vector>

#include "muscle/Thelen2003Model.h"

namespace sinew::testing {

inline Thelen2003Parameters arm26Curves(Thelen2003Parameters p) {
  p.fmaxTendonStrain = 0.033;
  p.kShapeActive = 0.5;
  p.kShapePassive = 4;
  p.af = 0.3;
  p.flen = 1.8;
  p.activationTimeConstant = 0.01;
  p.deactivationTimeConstant = 0.04;
  return p;
}

inline Thelen2003Parameters triLong() {
  Thelen2003Parameters p = arm26Curves({});
  p.maxIsometricForce = 798.52;
  p.optimalFiberLength = 0.134;
  p.tendonSlackLength = 0.143;
  p.pennationAngleAtOptimal = 0.20943951;
  return p;
}

inline Thelen2003Parameters bicLong() {
  Thelen2003Parameters p = arm26Curves({});
  p.maxIsometricForce = 624.3;
  p.optimalFiberLength = 0.1157;
  p.tendonSlackLength = 0.2723;
  p.pennationAngleAtOptimal = 0;
  return p;
}

struct NamedMuscle {
  std::string name;
  Thelen2003Parameters params;
};

/// Unpennated and pennated, 4.x and 2.x curve parameters, short and long tendons.
inline std::vector<NamedMuscle> equilibriumMuscles() {
  Thelen2003Parameters pennated;
  pennated.pennationAngleAtOptimal = 0.4;
  Thelen2003Parameters longTendon;
  longTendon.optimalFiberLength = 0.05;
  longTendon.tendonSlackLength = 0.4;
  longTendon.pennationAngleAtOptimal = 0.25;
  Thelen2003Parameters triLong4x = triLong();
  const Thelen2003Parameters defaults;
  triLong4x.fmaxTendonStrain = defaults.fmaxTendonStrain;
  triLong4x.kShapeActive = defaults.kShapeActive;
  triLong4x.kShapePassive = defaults.kShapePassive;
  triLong4x.af = defaults.af;
  triLong4x.flen = defaults.flen;
  return {{"defaults", {}},       {"pennated", pennated}, {"longTendon", longTendon},
          {"TRIlong", triLong()}, {"TRIlong4x", triLong4x}, {"BIClong", bicLong()}};
}

}  // namespace sinew::testing
