#include "io/StateLabels.h"

namespace sinew::stateLabels {
namespace {

// True if `label` is ".../<owner>/<leaf>" (any prefix, possibly empty, ending
// in '/'), e.g. "/jointset/knee/knee_angle/value" for owner knee_angle, leaf value.
bool endsWithSegments(std::string_view label, std::string_view owner, std::string_view leaf) {
  const std::size_t tail = owner.size() + 1 + leaf.size();
  if (owner.empty() || label.size() <= tail) return false;
  const std::size_t start = label.size() - tail;
  return label[start - 1] == '/' && label.substr(start, owner.size()) == owner &&
         label[start + owner.size()] == '/' && label.substr(label.size() - leaf.size()) == leaf;
}

}  // namespace

bool isCoordinateValue(std::string_view label, std::string_view coord) {
  return (!coord.empty() && label == coord) || endsWithSegments(label, coord, "value");
}

bool isCoordinateSpeed(std::string_view label, std::string_view coord) {
  if (coord.empty()) return false;
  if (label.size() == coord.size() + 2 && label.substr(0, coord.size()) == coord &&
      label.substr(coord.size()) == "_u")
    return true;
  return endsWithSegments(label, coord, "speed");
}

std::string legacyName(std::string_view path) {
  const std::size_t last = path.rfind('/');
  if (last == std::string_view::npos || last == 0) return {};
  const std::size_t prev = path.rfind('/', last - 1);
  const std::size_t ownerStart = prev == std::string_view::npos ? 0 : prev + 1;
  const std::string_view owner = path.substr(ownerStart, last - ownerStart);
  const std::string_view leaf = path.substr(last + 1);
  if (owner.empty() || leaf.empty()) return {};
  if (leaf == "value") return std::string(owner);
  if (leaf == "speed") return std::string(owner) + "_u";
  return std::string(owner) + "." + std::string(leaf);
}

}  // namespace sinew::stateLabels
