#include "io/osim/OsimReader.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "io/Storage.h"
#include "io/osim/ControlSetFile.h"
#include "io/osim/LegacyUpgrader.h"
#include "io/osim/OsimModelChecker.h"
#include "io/osim/XmlTree.h"
#include "io/osim/XmlValues.h"
#include "model/Contact.h"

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
  return tag == "WrapObjectSet" || tag == "ProbeSet" ||
         tag == "components";  // a frame's <components>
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
  /// After the whole model is read: controllers whose actuators are pending become
  /// pending too; the others get their controls files, read relative to the model file.
  void finishControllers(model::Model& m);

 private:
  void readValue(const XmlElement& e, Property& p, const Component& owner);
  void readObject(const XmlElement& objectElement, Property& p, const Component& owner);
  void readList(const std::vector<XmlElement>& items, Property& p, const Component& owner);
  void readSet(const XmlElement& setElement, Property& p, const Component& owner);
  void keepLaterContainer(const XmlElement& e, Component& owner);
  void makePending(model::Model& m, const Component& controller, const XmlElement& e, const std::string& why);
  void loadControlsFile(model::Controller& controller, const XmlElement& e);
  void prepareMesh(model::ContactMesh& mesh, const XmlElement& e);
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
  std::vector<std::pair<Component*, const XmlElement*>> controllers_;  // as read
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
  if (c->isA("Controller")) controllers_.emplace_back(c.get(), &e);
  if (auto* mesh = dynamic_cast<model::ContactMesh*>(c.get())) prepareMesh(*mesh, e);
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

// Controllers ------------------------------------------------------------------------
void ModelBuilder::finishControllers(model::Model& m) {
  std::set<std::string> actuators, pending;
  for (const model::Actuator* a : m.getActuators()) actuators.insert(a->getName());
  const Property& components = m.getSet("components");
  for (int i = 0; i < components.getListSize(); ++i)
    if (components.getListItem(i).isA("Actuator")) actuators.insert(components.getListItem(i).getName());
  for (const PendingComponent& p : result_.pending) pending.insert(p.name);
  const bool pendingForces = std::any_of(
      m.getSet("forceset").getExtraXml().begin(), m.getSet("forceset").getExtraXml().end(),
      [](const std::string& kept) { return !kept.starts_with("<groups"); });
  auto pendingReason = [&](const std::vector<std::string>& names) -> std::string {
    for (const std::string& name : names) {
      if (name == "ALL" && pendingForces) return "it controls ALL actuators and some forces are pending";
      if (!actuators.count(name) && pending.count(name)) return "its actuator '" + name + "' is pending";
    }
    return {};
  };
  for (const auto& [component, e] : controllers_) {
    auto& controller = static_cast<model::Controller&>(*component);
    std::string why = pendingReason(controller.getActuatorNames());
    if (why.empty()) loadControlsFile(controller, *e);
    const auto* playback = dynamic_cast<const model::ControlSetController*>(&controller);
    if (why.empty() && playback && playback->hasControlSet()) {  // its controls name actuators too
      std::vector<std::string> controlled;
      const model::ControlSet& controls = playback->getControlSet();
      for (int i = 0; i < controls.getNumControls(); ++i)
        controlled.push_back(controls.getControl(i).getActuatorName());
      why = pendingReason(controlled);
    }
    if (!why.empty()) makePending(m, *component, *e, why);
  }
  controllers_.clear();
}

// A controller cannot be built without its actuators: it is kept as XML, as they are.
void ModelBuilder::makePending(model::Model& m, const Component& controller, const XmlElement& e,
                               const std::string& why) {
  for (const char* set : {"controllerset", "components"}) {
    Property& list = m.updSet(set);
    for (int i = 0; i < list.getListSize(); ++i) {
      if (&list.getListItem(i) != &controller) continue;
      list.removeFromList(i);
      list.updExtraXml().push_back(formatXmlElement(e));
      result_.pending.push_back({e.tag, std::string(e.name()), file_, e.line, why});
      return;
    }
  }
}

// controls_file: next to the model file (as OpenSim's tools resolve it), else as given.
void ModelBuilder::loadControlsFile(model::Controller& controller, const XmlElement& e) {
  const XmlElement* fileElement = e.child("controls_file");
  if (!fileElement || fileElement->text.empty() || fileElement->text == "Unassigned") return;
  namespace fs = std::filesystem;
  const fs::path given(fileElement->text);
  const fs::path beside = fs::path(file_).parent_path() / given;
  const fs::path path = given.is_absolute() || !fs::exists(beside) ? given : beside;
  if (!fs::exists(path)) {
    warn(*fileElement, controller,
         "controls_file '" + fileElement->text + "' is found neither next to the model nor in the "
         "working directory; initSystem() fails unless the controls are given");
    return;
  }
  try {
    const bool table = path.extension() == ".sto" || path.extension() == ".mot";
    if (auto* prescribed = dynamic_cast<model::PrescribedController*>(&controller)) {
      prescribed->setControlsTable(Storage::read(path));
    } else if (auto* playback = dynamic_cast<model::ControlSetController*>(&controller)) {
      if (table) {
        playback->setControlSet(model::ControlSet::fromStorage(Storage::read(path)));
      } else {
        ControlSetReadResult read = readControlSetFile(path);
        for (OsimWarning& w : read.warnings) result_.warnings.push_back(std::move(w));
        playback->setControlSet(std::move(read.controls));
      }
    }
  } catch (const OsimError&) {
    throw;  // already names the controls file and its line
  } catch (const std::exception& error) {
    throw OsimError(file_, fileElement->line, controller.describe(),
                    std::string("cannot read controls_file: ") + error.what(), "fix or replace the controls file");
  }
}

// A contact mesh's file: looked up beside the model file first, read and checked
// now so that a bad mesh is reported with the model file's line; a missing file
// is a warning (initSystem() fails unless the mesh is given).
void ModelBuilder::prepareMesh(model::ContactMesh& mesh, const XmlElement& e) {
  mesh.setSearchDirectory(std::filesystem::path(file_).parent_path());
  const XmlElement* fileElement = e.child("filename");
  const int line = fileElement ? fileElement->line : e.line;
  if (mesh.getFilename().empty() || !std::filesystem::exists(mesh.resolveFilename())) {
    warn(fileElement ? *fileElement : e, mesh,
         "mesh file '" + mesh.getFilename() + "' is found neither next to the model nor in the "
         "working directory; initSystem() fails unless the mesh is given (ContactMesh::setMesh)");
    return;
  }
  try {
    mesh.loadMesh();
  } catch (const std::exception& error) {
    throw OsimError(file_, line, mesh.describe(), error.what(),
                    "give a closed, consistently oriented triangle mesh (.obj, .stl or .vtp)");
  }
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
  ModelBuilder builder(registry, doc.source, result);
  builder.fill(*modelElement, *result.model);
  builder.finishControllers(*result.model);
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
