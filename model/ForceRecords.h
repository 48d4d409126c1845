#pragma once
// What the forces' getRecordLabels/getRecordValues share (model/Forces.cpp,
// model/Contact.cpp): OpenSim's frame names in labels, X-Y-Z label triples and
// Vec3 values appended to a row.
#include <string>
#include <vector>

#include "engine/spatial/Spatial.h"

namespace sinew::model::records {

/// The last segment of a socket path: "/bodyset/b" -> "b" (OpenSim labels use frame names).
inline std::string frameName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Labels <prefix><axis> for axis X, Y, Z (or the given three suffixes).
inline void appendXYZ(std::vector<std::string>& labels, const std::string& prefix,
                      const char* const (&axes)[3] = {"X", "Y", "Z"}) {
  for (const char* axis : axes) labels.push_back(prefix + axis);
}

inline void appendVec3(std::vector<double>& values, const Vec3& v) {
  values.insert(values.end(), v.data(), v.data() + 3);
}

}  // namespace sinew::model::records
