#include "io/osim/ControlSetFile.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "io/osim/LegacyUpgrader.h"
#include "io/osim/OsimReader.h"
#include "io/osim/XmlTree.h"

namespace sinew::io {
namespace {

using model::ControlLinear;
using model::ControlLinearNode;

const XmlElement& findControlSet(const XmlDocument& doc) {
  if (doc.root.tag == "ControlSet") return doc.root;
  if (const XmlElement* e = doc.root.child("ControlSet")) return *e;
  throw OsimError(doc.source, doc.root.line, "<" + doc.root.tag + ">", "the file holds no <ControlSet>",
                  "give a ControlSet file (<ControlSet><objects><ControlLinear>..), e.g. a "
                  "ControlSetController's or ForwardTool's controls_file");
}

/// Node times of one list strictly increasing and every value finite, checked on
/// the XML so that the message points at the node's line.
void checkNodes(const XmlElement& controlElement, const ControlLinear& control, const std::string& file) {
  for (const char* listName : {"x_nodes", "min_nodes", "max_nodes"}) {
    const XmlElement* list = controlElement.child(listName);
    const model::Property& nodes = control.getProperty(listName);
    if (!list) continue;
    int i = 0;
    for (const XmlElement& e : list->children) {
      if (e.tag != "ControlLinearNode" || i >= nodes.getListSize()) continue;
      const auto& node = static_cast<const ControlLinearNode&>(nodes.getListItem(i));
      const std::string where = control.describe() + ", " + listName + " node " + std::to_string(i);
      if (!std::isfinite(node.getTime()) || !std::isfinite(node.getValue()))
        throw OsimError(file, e.line, where,
                        "t = " + std::to_string(node.getTime()) + ", value = " + std::to_string(node.getValue()) +
                            " is not finite",
                        "give finite numbers");
      if (i > 0) {
        const double before = static_cast<const ControlLinearNode&>(nodes.getListItem(i - 1)).getTime();
        if (node.getTime() <= before)
          throw OsimError(file, e.line, where,
                          "t = " + std::to_string(node.getTime()) + " is not after the previous node's t = " +
                              std::to_string(before),
                          "order the nodes by time, each time once");
      }
      ++i;
    }
  }
}

std::unique_ptr<ControlLinear> readControl(const XmlElement& e, const std::string& file,
                                           const model::ComponentRegistry& registry, OsimWarnings& warnings) {
  auto control = std::make_unique<ControlLinear>();
  ModelReadResult diagnostics;
  fillComponent(e, *control, registry, file, diagnostics);
  for (OsimWarning& w : diagnostics.warnings) warnings.push_back(std::move(w));
  checkNodes(e, *control, file);
  try {
    control->validate();
  } catch (const std::invalid_argument& error) {
    throw OsimError(file, e.line, control->describe(), error.what(), "fix the control's properties");
  }
  return control;
}

ControlSetReadResult buildControlSet(const XmlDocument& doc) {
  const XmlElement& set = findControlSet(doc);
  ControlSetReadResult out{model::ControlSet(std::string(set.name())), {}};
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  for (const XmlElement& part : set.children) {
    if (part.tag == "groups" || part.tag == "defaults") continue;
    if (part.tag != "objects") {
      out.warnings.push_back({doc.source, part.line, "ControlSet '" + out.controls.getName() + "'",
                              "unknown element <" + part.tag + "> (a ControlSet holds <objects>); it is ignored"});
      continue;
    }
    for (const XmlElement& e : part.children) {
      if (e.tag == "ControlLinear") {
        out.controls.addControl(readControl(e, doc.source, registry, out.warnings));
      } else {
        out.warnings.push_back({doc.source, e.line, "<" + e.tag + "> '" + std::string(e.name()) + "'",
                                "only ControlLinear controls are supported; it is left out"});
      }
    }
  }
  return out;
}

/// Every property written, in table order (OpenSim writes them all).
XmlElement toXml(const model::Component& c) {
  XmlElement out(c.typeName(), 0);
  if (!c.getName().empty()) out.setAttribute("name", c.getName());
  for (int i = 0; i < c.getNumProperties(); ++i) {
    const model::Property& p = c.getProperty(i);
    if (p.getKind() == model::PropertyKind::ObjectList) {
      XmlElement& list = out.addChild(p.getName(), 0);
      for (int k = 0; k < p.getListSize(); ++k) list.children.push_back(toXml(p.getListItem(k)));
    } else if (!p.isObjectKind()) {
      out.addChild(p.getName(), 0, p.toText());
    }
  }
  return out;
}

}  // namespace

ControlSetReadResult readControlSetFile(const std::filesystem::path& path) {
  return buildControlSet(readXmlFile(path));
}

ControlSetReadResult parseControlSet(std::string_view text, std::string source) {
  return buildControlSet(parseXml(text, std::move(source)));
}

std::string formatControlSet(const model::ControlSet& controls) {
  XmlElement root("OpenSimDocument", 0);
  root.setAttribute("Version", std::to_string(kLatestOsimVersion));
  XmlElement& set = root.addChild("ControlSet", 0);
  set.setAttribute("name", controls.getName());
  XmlElement& objects = set.addChild("objects", 0);
  for (int i = 0; i < controls.getNumControls(); ++i) objects.children.push_back(toXml(controls.getControl(i)));
  set.addChild("groups", 0);
  return formatXml(root);
}

void writeControlSetFile(const model::ControlSet& controls, const std::filesystem::path& path, WriteMode mode) {
  if (mode == WriteMode::RefuseExisting && std::filesystem::exists(path))
    throw std::runtime_error("writeControlSetFile: " + path.string() +
                             " already exists; it is left unchanged. Choose another path or pass "
                             "WriteMode::Overwrite");
  const std::string text = formatControlSet(controls);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !out.write(text.data(), static_cast<std::streamsize>(text.size())))
    throw std::runtime_error("writeControlSetFile: cannot write " + path.string() +
                             "; check that the folder exists and is writable");
}

}  // namespace sinew::io
