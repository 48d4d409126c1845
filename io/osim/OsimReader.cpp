#include "io/osim/OsimReader.h"

#include <algorithm>
#include <stdexcept>

#include "io/osim/LegacyUpgrader.h"
#include "io/osim/OsimModelChecker.h"
#include "io/osim/XmlTree.h"
#include "io/osim/XmlValues.h"

namespace sinew::io {

bool isLaterComponentType(std::string_view type) {
  static constexpr std::string_view kWords[] = {
      "Muscle",   "Wrap",        "Contact",    "Controller", "Probe",     "Ligament",
      "PathSpring", "PathActuator", "ElasticFoundationForce", "HuntCrossleyForce",
      "SmoothSphereHalfSpaceForce", "ExpressionBased", "McKibbenActuator",
      "ActivationCoordinateActuator", "StationDefinedFrame", "Station", "GeometryPath",
      "ExternalLoads", "DeGrooteFregly", "Blankevoort1991Ligament"};
  return std::any_of(std::begin(kWords), std::end(kWords),
                     [&](std::string_view w) { return type.find(w) != std::string_view::npos; });
}

namespace {

using model::Component;
using model::Property;
using model::PropertyKind;
using model::XmlForm;

// Owner-level containers the model does not have yet: kept verbatim, members pending.
bool isLaterContainer(std::string_view tag) {
  return tag == "WrapObjectSet" || tag == "ControllerSet" || tag == "ContactGeometrySet" ||
         tag == "ProbeSet" || tag == "components";  // a frame's <components>
}
// Owner-level elements that are visual only: kept verbatim, no warning.
bool isVisualOnly(std::string_view tag) { return tag == "ModelVisualPreferences"; }

std::string describe(const XmlElement& e) {
  return e.name().empty() ? e.tag : e.tag + " '" + std::string(e.name()) + "'";
}

class ModelBuilder {
 public:
  ModelBuilder(const model::ComponentRegistry& registry, const std::string& file,
               ModelReadResult& result)
      : registry_(registry), file_(file), result_(result) {}

  void fill(const XmlElement& e, Component& c);

 private:
  void readValue(const XmlElement& e, Property& p, const Component& owner);
  void readObject(const XmlElement& objectElement, Property& p, const Component& owner);
  void readList(const std::vector<XmlElement>& items, Property& p, const Component& owner);
  void readSet(const XmlElement& setElement, Property& p, const Component& owner);
  void keepLaterContainer(const XmlElement& e, Component& owner);
  /// A new component for `e`, filled; null (and pending) when the registry lacks the type.
  std::unique_ptr<Component> create(const XmlElement& e, const Property& p, const Component& owner);
  Property* findBySetTypeOrName(Component& c, const XmlElement& e);
  void addPending(const XmlElement& e, bool later) {
    result_.pending.push_back({e.tag, std::string(e.name()), file_, e.line,
                               later ? "not implemented yet" : "not in the registry"});
  }
  void warn(const XmlElement& e, const Component& owner, std::string message) {
    result_.warnings.push_back({file_, e.line, owner.describe(), std::move(message)});
  }

  const model::ComponentRegistry& registry_;
  const std::string& file_;
  ModelReadResult& result_;
};

void ModelBuilder::fill(const XmlElement& e, Component& c) {
  if (e.hasAttribute("name")) c.setName(std::string(e.name()));
  for (const XmlElement& child : e.children) {
    Property* p = c.updFindProperty(child.tag);
    if (p && !p->isObjectKind()) {
      readValue(child, *p, c);
    } else if (p && p->getKind() == PropertyKind::Object) {
      if (p->getXmlForm() == XmlForm::InlineObject) readObject(child, *p, c);
      else if (!child.children.empty()) readObject(child.children.front(), *p, c);
      else p->setIsSet(true);  // <prescribed_function/>: written empty, stays absent
    } else if (p && p->getKind() == PropertyKind::ObjectList) {
      readList(child.children, *p, c);
    } else if (Property* q = findBySetTypeOrName(c, child)) {
      if (q->getKind() == PropertyKind::ObjectList) readSet(child, *q, c);
      else readObject(child, *q, c);  // NamedObject: <LinearFunction name="function">
    } else if (isLaterContainer(child.tag) || isVisualOnly(child.tag)) {
      keepLaterContainer(child, c);
    } else if (isLaterComponentType(child.tag)) {
      addPending(child, true);
      c.updExtraXml().push_back(formatXmlElement(child));
    } else {
      warn(child, c,
           "unknown element <" + child.tag + "> (not a property of " + c.typeName() +
               "); it is left out of the model. Check its spelling, or whether it belongs to "
               "another component");
    }
  }
}

Property* ModelBuilder::findBySetTypeOrName(Component& c, const XmlElement& e) {
  for (int i = 0; i < c.getNumProperties(); ++i) {
    Property& p = c.updProperty(i);
    if (p.getXmlForm() == XmlForm::Set && p.getSetTypeName() == e.tag &&
        (e.name().empty() || e.name() == p.getName() || e.name() == p.getSetTypeName() ||
         c.findProperty(e.name()) == nullptr))
      return &p;
    if (p.getXmlForm() == XmlForm::NamedObject && e.name() == p.getName()) return &p;
  }
  return nullptr;
}

bool isNumericKind(PropertyKind k) {
  return k == PropertyKind::Double || k == PropertyKind::Int || k == PropertyKind::Vec3 ||
         k == PropertyKind::Vec6 || k == PropertyKind::DoubleList;
}

bool hasNanToken(std::string_view text) {
  bool nan = false;
  forEachToken(text, [&](std::string_view token) {
    if (!token.empty() && (token.front() == '+' || token.front() == '-')) token.remove_prefix(1);
    nan = nan || (token.size() >= 3 && (token[0] | 0x20) == 'n' && (token[1] | 0x20) == 'a' &&
                  (token[2] | 0x20) == 'n');
  });
  return nan;
}

void ModelBuilder::readValue(const XmlElement& e, Property& p, const Component& owner) {
  if (isNumericKind(p.getKind()) && hasNanToken(e.text))
    throw OsimError(file_, e.line, owner.describe() + ", <" + e.tag + ">",
                    "the value '" + e.text + "' holds NaN",
                    "give a number (Inf and -Inf are accepted); NaN parameters only surface later "
                    "as NaN states");
  try {
    p.fromText(e.text);
  } catch (const std::exception& error) {
    throw OsimError(file_, e.line, owner.describe(), error.what(),
                    std::string("write <") + e.tag + "> as " + p.getKindName());
  }
}

std::unique_ptr<Component> ModelBuilder::create(const XmlElement& e, const Property& p,
                                                const Component& owner) {
  std::unique_ptr<Component> c = registry_.tryCreate(e.tag);
  if (!c) {
    addPending(e, isLaterComponentType(e.tag));
    if (!isLaterComponentType(e.tag))
      warn(e, owner,
           "component type <" + e.tag + "> is not in the registry; the model is loaded without '" +
               std::string(e.name()) + "'. Register a factory for it (ComponentRegistry::add) to "
               "load it");
    return nullptr;
  }
  if (!p.getCategory().empty() && !c->isA(p.getCategory()))
    throw OsimError(file_, e.line, owner.describe(),
                    "<" + e.tag + "> is a " + c->category() + ", but property '" + p.getName() +
                        "' holds a " + p.getCategory(),
                    "move " + describe(e) + " to where a " + c->category() + " belongs");
  fill(e, *c);
  return c;
}

void ModelBuilder::readObject(const XmlElement& objectElement, Property& p,
                              const Component& owner) {
  if (p.hasObject() && objectElement.tag == p.getObject().typeName()) {
    fill(objectElement, p.updObject());  // keeps what the owner made (Ground, SpatialTransform)
    p.setIsSet(true);
    return;
  }
  std::unique_ptr<Component> c = create(objectElement, p, owner);
  if (!c) {
    p.updExtraXml().push_back(formatXmlElement(objectElement));
    return;
  }
  p.setObject(std::move(c));
}

void ModelBuilder::readList(const std::vector<XmlElement>& items, Property& p,
                            const Component& owner) {
  p.setIsSet(true);
  for (const XmlElement& item : items) {
    std::unique_ptr<Component> c = create(item, p, owner);
    if (c) p.appendToList(std::move(c));
    else p.updExtraXml().push_back(formatXmlElement(item));
  }
}

void ModelBuilder::readSet(const XmlElement& setElement, Property& p, const Component& owner) {
  for (const XmlElement& part : setElement.children) {
    if (part.tag == "objects") readList(part.children, p, owner);
    else if (part.tag == "groups") p.updExtraXml().push_back(formatXmlElement(part));
    else
      warn(part, owner,
           "unknown element <" + part.tag + "> in <" + setElement.tag +
               "> (a set holds <objects> and <groups>); it is left out of the model");
  }
  p.setIsSet(true);
}

void ModelBuilder::keepLaterContainer(const XmlElement& e, Component& owner) {
  owner.updExtraXml().push_back(formatXmlElement(e));
  const XmlElement* objects = e.tag == "components" ? &e : e.child("objects");
  if (objects)
    for (const XmlElement& member : objects->children) addPending(member, true);
}

}  // namespace

namespace {

ModelReadResult buildModel(XmlDocument& doc, const model::ComponentRegistry& registry) {
  ModelReadResult result;
  result.fileVersion = doc.originalVersion;
  XmlElement* modelElement = findModelElement(doc);
  if (!modelElement)
    throw OsimError(doc.source, doc.root.line, "<" + doc.root.tag + ">",
                    "the file holds no <Model> (it may be a setup file)",
                    "give a model file: <OpenSimDocument Version=\"40000\"><Model name=..>");
  upgradeOsimDocument(doc, result.warnings);
  checkOsimModel(*modelElement, doc.source, result.warnings);
  result.model = std::make_unique<model::Model>();
  ModelBuilder(registry, doc.source, result).fill(*modelElement, *result.model);
  return result;
}

}  // namespace

void fillComponent(const XmlElement& e, model::Component& component,
                   const model::ComponentRegistry& registry, const std::string& file,
                   ModelReadResult& diagnostics) {
  ModelBuilder(registry, file, diagnostics).fill(e, component);
}

ModelReadResult parseOsim(std::string_view text, std::string source,
                          const model::ComponentRegistry& registry) {
  XmlDocument doc = parseXml(text, std::move(source));
  return buildModel(doc, registry);
}

ModelReadResult readOsim(const std::filesystem::path& path,
                         const model::ComponentRegistry& registry) {
  XmlDocument doc = readXmlFile(path);
  return buildModel(doc, registry);
}

}  // namespace sinew::io
