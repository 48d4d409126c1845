#pragma once
// Marker (category "Marker"): socket_parent_frame, location (0 0 0, in the
// parent frame), fixed (false).
#include "model/Component.h"

namespace sinew::model {

class Marker final : public ComponentBase<Marker> {
 public:
  Marker();
  Marker(std::string name, std::string parentFrame, const Vec3& location);
  const char* typeName() const override { return "Marker"; }
  const char* category() const override { return "Marker"; }
  const std::string& getParentFramePath() const { return getString(parent_); }
  const Vec3& getLocation() const { return getVec3(location_); }
  void setLocation(const Vec3& p) { setVec3(location_, p); }
  void validate() const override;

 private:
  int parent_, location_, fixed_;
};

}  // namespace sinew::model
