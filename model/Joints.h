#pragma once
// The fixed joint kinds, each with its engine mobilizer (see each mobilizer's
// header for the q and u layout):
//   WeldJoint        none                       WeldMobilizer
//   PinJoint         rz                         PinMobilizer (about Z)
//   SliderJoint      tx                         SliderMobilizer (along X)
//   UniversalJoint   rx, ry                     UniversalMobilizer
//   PlanarJoint      rz, tx, ty                 PlanarMobilizer
//   GimbalJoint      X, Y, Z body-fixed         GimbalMobilizer, u = qdot
//   BallJoint        X, Y, Z body-fixed         BallEulerMobilizer, u = w_FM in F
//   EllipsoidJoint   X, Y, Z body-fixed         EllipsoidMobilizer, u = w_FM in F;
//                    radii_x_y_z (NaN: must be given)
//   FreeJoint        X, Y, Z rotations, then    FreeEulerMobilizer, u = [w_FM; v_FM] in F
//                    X, Y, Z translations
// Each constructor with a name creates the coordinates "<name>_coord_<i>".
#include "model/Joint.h"

namespace sinew::model {

/// Joint kinds differing only in the mobilizer and the coordinate layout.
template <class Derived, int N>
class FixedJoint : public ComponentBase<Derived, Joint> {
 public:
  explicit FixedJoint(std::string name = {}) : ComponentBase<Derived, Joint>(std::move(name), N) {}
  FixedJoint(std::string name, const std::string& parentPath, const std::string& childPath)
      : ComponentBase<Derived, Joint>(std::move(name), parentPath, childPath, N) {}
  int requiredNumCoordinates() const override { return N; }
};

class WeldJoint final : public FixedJoint<WeldJoint, 0> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "WeldJoint"; }
  MotionType coordinateMotionType(int) const override { return MotionType::Undefined; }
  Mobilizer createMobilizer() const override { return WeldMobilizer{}; }
};

class PinJoint final : public FixedJoint<PinJoint, 1> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "PinJoint"; }
  MotionType coordinateMotionType(int) const override { return MotionType::Rotational; }
  Mobilizer createMobilizer() const override { return PinMobilizer{}; }
};

class SliderJoint final : public FixedJoint<SliderJoint, 1> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "SliderJoint"; }
  MotionType coordinateMotionType(int) const override { return MotionType::Translational; }
  Mobilizer createMobilizer() const override { return SliderMobilizer{}; }
};

class UniversalJoint final : public FixedJoint<UniversalJoint, 2> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "UniversalJoint"; }
  MotionType coordinateMotionType(int) const override { return MotionType::Rotational; }
  Mobilizer createMobilizer() const override { return UniversalMobilizer{}; }
};

class PlanarJoint final : public FixedJoint<PlanarJoint, 3> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "PlanarJoint"; }
  MotionType coordinateMotionType(int i) const override {
    return i == 0 ? MotionType::Rotational : MotionType::Translational;
  }
  Mobilizer createMobilizer() const override { return PlanarMobilizer{}; }
};

class GimbalJoint final : public FixedJoint<GimbalJoint, 3> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "GimbalJoint"; }
  MotionType coordinateMotionType(int) const override { return MotionType::Rotational; }
  Mobilizer createMobilizer() const override { return GimbalMobilizer{}; }
};

class BallJoint final : public FixedJoint<BallJoint, 3> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "BallJoint"; }
  MotionType coordinateMotionType(int) const override { return MotionType::Rotational; }
  Mobilizer createMobilizer() const override { return BallEulerMobilizer{}; }
};

class FreeJoint final : public FixedJoint<FreeJoint, 6> {
 public:
  using FixedJoint::FixedJoint;
  const char* typeName() const override { return "FreeJoint"; }
  MotionType coordinateMotionType(int i) const override {
    return i < 3 ? MotionType::Rotational : MotionType::Translational;
  }
  Mobilizer createMobilizer() const override { return FreeEulerMobilizer{}; }
};

class EllipsoidJoint final : public FixedJoint<EllipsoidJoint, 3> {
 public:
  explicit EllipsoidJoint(std::string name = {});
  EllipsoidJoint(std::string name, const std::string& parentPath, const std::string& childPath,
                 const Vec3& radii);
  const char* typeName() const override { return "EllipsoidJoint"; }
  const Vec3& getRadii() const { return getVec3(radii_); }
  void setRadii(const Vec3& r) { setVec3(radii_, r); }
  MotionType coordinateMotionType(int) const override { return MotionType::Rotational; }
  Mobilizer createMobilizer() const override;
  void validate() const override;

 private:
  int radii_;
};

}  // namespace sinew::model
