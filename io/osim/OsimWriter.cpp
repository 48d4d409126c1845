#include "io/osim/OsimWriter.h"

#include <fstream>
#include <stdexcept>

#include "io/osim/LegacyUpgrader.h"
#include "io/osim/XmlTree.h"

namespace sinew::io {
namespace {

using model::Component;
using model::Property;
using model::PropertyKind;
using model::XmlForm;

XmlElement toXml(const Component& c);

// Kept XML text back into elements (it was written by formatXmlElement).
void appendKept(const std::vector<std::string>& kept, XmlElement& parent) {
  for (const std::string& text : kept)
    parent.children.push_back(parseXml(text, "kept XML").root);
}

void appendListItems(const Property& p, XmlElement& parent) {
  for (int i = 0; i < p.getListSize(); ++i) parent.children.push_back(toXml(p.getListItem(i)));
}

void appendObjectProperty(const Property& p, XmlElement& out) {
  switch (p.getXmlForm()) {
    case XmlForm::InlineObject:
      if (p.hasObject()) out.children.push_back(toXml(p.getObject()));
      appendKept(p.getExtraXml(), out);
      return;
    case XmlForm::NamedObject:
      if (p.hasObject()) {
        XmlElement e = toXml(p.getObject());
        e.setAttribute("name", p.getName());
        out.children.push_back(std::move(e));
      }
      appendKept(p.getExtraXml(), out);
      return;
    default: {
      if (!p.hasObject() && !p.isSet() && p.getExtraXml().empty()) return;
      XmlElement& wrapper = out.addChild(p.getName(), 0);
      if (p.hasObject()) wrapper.children.push_back(toXml(p.getObject()));
      appendKept(p.getExtraXml(), wrapper);
    }
  }
}

void appendListProperty(const Property& p, XmlElement& out) {
  if (p.getXmlForm() != XmlForm::Set) {
    if (p.getListSize() == 0 && !p.isSet() && p.getExtraXml().empty()) return;
    XmlElement& list = out.addChild(p.getName(), 0);
    appendListItems(p, list);
    appendKept(p.getExtraXml(), list);
    return;
  }
  XmlElement set(p.getSetTypeName(), 0);
  set.setAttribute("name", p.getName());
  XmlElement& objects = set.addChild("objects", 0);
  appendListItems(p, objects);
  std::vector<XmlElement> groups;  // after the members (adding to `set` would move `objects`)
  for (const std::string& text : p.getExtraXml()) {  // kept members, then <groups> if read
    XmlElement kept = parseXml(text, "kept XML").root;
    if (kept.tag == "groups") groups.push_back(std::move(kept));
    else objects.children.push_back(std::move(kept));
  }
  for (XmlElement& g : groups) set.children.push_back(std::move(g));
  out.children.push_back(std::move(set));
}

XmlElement toXml(const Component& c) {
  XmlElement out(c.typeName(), 0);
  if (!c.getName().empty()) out.setAttribute("name", c.getName());
  for (int i = 0; i < c.getNumProperties(); ++i) {
    const Property& p = c.getProperty(i);
    if (p.getKind() == PropertyKind::Object) appendObjectProperty(p, out);
    else if (p.getKind() == PropertyKind::ObjectList) appendListProperty(p, out);
    else if (p.isSet() || !p.isDefault()) out.addChild(p.getName(), 0, p.toText());
  }
  appendKept(c.getExtraXml(), out);
  return out;
}

}  // namespace

std::string formatOsim(const model::Model& model) {
  XmlElement root("OpenSimDocument", 0);
  root.setAttribute("Version", std::to_string(kLatestOsimVersion));
  root.children.push_back(toXml(model));
  return formatXml(root);
}

void writeOsim(const model::Model& model, const std::filesystem::path& path, WriteMode mode) {
  if (mode == WriteMode::RefuseExisting && std::filesystem::exists(path))
    throw std::runtime_error("writeOsim: " + path.string() +
                             " already exists; it is left unchanged. Choose another path or pass "
                             "WriteMode::Overwrite");
  const std::string text = formatOsim(model);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !out.write(text.data(), static_cast<std::streamsize>(text.size())))
    throw std::runtime_error("writeOsim: cannot write " + path.string() +
                             "; check that the folder exists and is writable");
}

}  // namespace sinew::io
