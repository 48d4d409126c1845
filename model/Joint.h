#pragma once
// Joint: connects a parent frame F to a child frame M (category "Joint").
// Properties (OpenSim's order):
//   socket_parent_frame, socket_child_frame   paths: "/ground", "/bodyset/femur_r",
//                                             or the bare name of one of `frames`
//   coordinates   ObjectList of Coordinate, in the joint's q order
//   frames        ObjectList of PhysicalOffsetFrame (usually "<body>_offset")
// The motion is between the joint frames: the mobilizer's F is the parent frame
// (its body plus offsets) and its M the child frame. A joint whose child frame
// is on the inboard side of the tree (a "reversed" joint) is not supported yet.
#include <memory>
#include <string>

#include "engine/tree/Mobilizer.h"
#include "model/Coordinate.h"
#include "model/Frames.h"

namespace sinew::model {

class Joint : public Component {
 public:
  const char* category() const override { return "Joint"; }

  const std::string& getParentFramePath() const { return getString(parent_); }
  void setParentFramePath(std::string p) { setString(parent_, std::move(p)); }
  const std::string& getChildFramePath() const { return getString(child_); }
  void setChildFramePath(std::string p) { setString(child_, std::move(p)); }

  /// Connects `parentPath` and `childPath` through two new offset frames
  /// "<parent body>_offset" and "<child body>_offset" (OpenSim's Joint
  /// constructor with locations and orientations, body-fixed X-Y-Z radians).
  void connect(const std::string& parentPath, const Vec3& locationInParent,
               const Vec3& orientationInParent, const std::string& childPath,
               const Vec3& locationInChild, const Vec3& orientationInChild);

  int getNumCoordinates() const;
  const Coordinate& getCoordinate(int i) const;
  Coordinate& updCoordinate(int i);
  /// Throws std::invalid_argument listing the joint's coordinates when absent.
  const Coordinate& getCoordinate(std::string_view name) const;
  Coordinate& updCoordinate(std::string_view name);
  Coordinate& addCoordinate(std::unique_ptr<Coordinate> c);
  int getNumFrames() const;
  const PhysicalOffsetFrame& getFrame(int i) const;
  PhysicalOffsetFrame& addFrame(std::unique_ptr<PhysicalOffsetFrame> f);

  /// Coordinates the kind needs (CustomJoint: those listed, 1..6; Weld: 0).
  virtual int requiredNumCoordinates() const = 0;
  /// Motion type of coordinate i (CustomJoint: derived from the transform).
  virtual MotionType coordinateMotionType(int i) const = 0;
  /// The engine mobilizer; coordinate i of the joint is q i of the mobilizer.
  /// Throws std::invalid_argument naming the joint.
  virtual Mobilizer createMobilizer() const = 0;
  /// The mobilizer and the rotation R_FJ of its frames: it moves M R_FJ relative
  /// to F R_FJ, which is the same motion of the child when the mobilizer is the
  /// joint's motion expressed in the rotated frames. Identity but for a CustomJoint
  /// that is a plain pin or slider (which then runs on the faster Pin / Slider
  /// kernels).
  struct PlacedMobilizer {
    Mobilizer mobilizer;
    Rotation R_FJ;
  };
  virtual PlacedMobilizer createPlacedMobilizer() const { return {createMobilizer(), Rotation()}; }
  /// Sockets set, coordinate count right, coordinate names unique.
  void validate() const override;

 protected:
  /// Creates the kind's coordinates "<name>_coord_<i>" with OpenSim's ranges.
  Joint(std::string name, int numCoordinates);
  Joint(std::string name, const std::string& parentPath, const std::string& childPath,
        int numCoordinates);
  int parent_, child_, coordinates_, frames_;
};

}  // namespace sinew::model
