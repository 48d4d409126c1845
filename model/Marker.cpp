#include "model/Marker.h"

namespace sinew::model {

Marker::Marker() {
  parent_ = addProperty(Property::makeString("socket_parent_frame", ""));
  location_ = addProperty(Property::makeVec3("location", Vec3::Zero()));
  fixed_ = addProperty(Property::makeBool("fixed", false));
}

Marker::Marker(std::string name, std::string parentFrame, const Vec3& location) : Marker() {
  setName(std::move(name));
  setString(parent_, std::move(parentFrame));
  setLocation(location);
}

void Marker::validate() const {
  if (getParentFramePath().empty()) failProperty("socket_parent_frame", "no frame given");
  requireFinite(location_);
}

}  // namespace sinew::model
