#pragma once
// CustomJoint: up to six coordinates driving three rotations and three
// translations through functions (engine FunctionBasedMobilizer).
//   TransformAxis     coordinates (StringList: names of the joint's coordinates,
//                     one per function argument), axis (Vec3, in F),
//                     function (NamedObject: <LinearFunction name="function">, optional)
//   SpatialTransform  rotation1, rotation2, rotation3, translation1, translation2,
//                     translation3 (each a NamedObject TransformAxis: <TransformAxis
//                     name="rotation1">); default axes X, Y, Z for each triple
//   CustomJoint       the Joint properties, then SpatialTransform (InlineObject)
// R_FM = R(f1, a1) R(f2, a2) R(f3, a3) (body-fixed), p_FM = f4 b1 + f5 b2 + f6 b3 in F.
// An axis without a function takes LinearFunction(1, 0) with one coordinate and
// Constant(0) with none (several coordinates and no function is an error). The
// mobilizer's q order is the joint's `coordinates` order. A listed coordinate
// that drives no axis is an error (its mobility would have no inertia). Motion
// types: Rotational if a rotation axis uses the coordinate through a
// LinearFunction of slope +-1, else Translational if a translation axis does,
// else Coupled.
#include <array>

#include "model/Joint.h"

namespace sinew::model {

class TransformAxis final : public ComponentBase<TransformAxis> {
 public:
  TransformAxis();
  TransformAxis(std::string name, const Vec3& axis);
  const char* typeName() const override { return "TransformAxis"; }
  const char* category() const override { return "TransformAxis"; }
  const std::vector<std::string>& getCoordinateNames() const { return getStringList(coordinates_); }
  void setCoordinateNames(std::vector<std::string> names) { setStringList(coordinates_, std::move(names)); }
  const Vec3& getAxis() const { return getVec3(axis_); }
  void setAxis(const Vec3& a) { setVec3(axis_, a); }
  bool hasFunction() const;
  const FunctionComponent& getFunction() const;
  void setFunction(std::unique_ptr<FunctionComponent> f);
  void validate() const override;

 private:
  int coordinates_, axis_, function_;
};

class SpatialTransform final : public ComponentBase<SpatialTransform> {
 public:
  SpatialTransform();
  const char* typeName() const override { return "SpatialTransform"; }
  const char* category() const override { return "SpatialTransform"; }
  /// 0..2 rotation1..3, 3..5 translation1..3.
  const TransformAxis& getAxis(int i) const;
  TransformAxis& updAxis(int i);

 private:
  std::array<int, 6> axes_{};
};

class CustomJoint final : public ComponentBase<CustomJoint, Joint> {
 public:
  CustomJoint();
  /// The coordinates are given by name (created here, in q order).
  CustomJoint(std::string name, const std::string& parentPath, const std::string& childPath,
              const std::vector<std::string>& coordinateNames);
  const char* typeName() const override { return "CustomJoint"; }
  const SpatialTransform& getSpatialTransform() const;
  SpatialTransform& updSpatialTransform();
  int requiredNumCoordinates() const override;
  MotionType coordinateMotionType(int i) const override;
  Mobilizer createMobilizer() const override;
  /// A single coordinate q driving one axis as the angle (or displacement) q itself,
  /// every other axis still: a PinMobilizer (SliderMobilizer) in frames rotated so
  /// that its Z (X) is the axis. Otherwise the function-based mobilizer.
  PlacedMobilizer createPlacedMobilizer() const override;
  void validate() const override;

 private:
  int transform_;
};

}  // namespace sinew::model
