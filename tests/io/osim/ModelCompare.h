#pragma once
// Test helper: the first difference between two component trees, compared
// through the reflective properties (type, name, every property's set flag
// and text, owned objects and lists recursively, the XML kept verbatim).
// Empty when the trees are the same.
#include <string>

#include "model/Component.h"

namespace sinew::test {

inline std::string firstDifference(const model::Component& a, const model::Component& b,
                                   const std::string& path = "") {
  const std::string here = path + "/" + a.typeName() + "[" + a.getName() + "]";
  if (std::string(a.typeName()) != b.typeName() || a.getName() != b.getName())
    return here + ": type/name " + a.typeName() + " '" + a.getName() + "' vs " + b.typeName() +
           " '" + b.getName() + "'";
  if (a.getNumProperties() != b.getNumProperties()) return here + ": property count differs";
  for (int i = 0; i < a.getNumProperties(); ++i) {
    const model::Property& p = a.getProperty(i);
    const model::Property& q = b.getProperty(i);
    const std::string where = here + "." + p.getName();
    if (p.getExtraXml() != q.getExtraXml()) return where + ": kept XML differs";
    if (p.getKind() == model::PropertyKind::Object) {
      if (p.hasObject() != q.hasObject()) return where + ": object present in one only";
      if (p.hasObject()) {
        const std::string d = firstDifference(p.getObject(), q.getObject(), where);
        if (!d.empty()) return d;
      }
    } else if (p.getKind() == model::PropertyKind::ObjectList) {
      if (p.getListSize() != q.getListSize())
        return where + ": list sizes " + std::to_string(p.getListSize()) + " vs " +
               std::to_string(q.getListSize());
      for (int k = 0; k < p.getListSize(); ++k) {
        const std::string d = firstDifference(p.getListItem(k), q.getListItem(k), where);
        if (!d.empty()) return d;
      }
    } else {
      const bool pWritten = p.isSet() || !p.isDefault();
      const bool qWritten = q.isSet() || !q.isDefault();
      if (pWritten != qWritten) return where + ": given in one only";
      if (p.toText() != q.toText()) return where + ": '" + p.toText() + "' vs '" + q.toText() + "'";
    }
  }
  if (a.getExtraXml() != b.getExtraXml()) return here + ": kept XML differs";
  return {};
}

}  // namespace sinew::test
