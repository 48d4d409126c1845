#include "model/Controllers.h"

#include <algorithm>
#include <stdexcept>

#include "model/Model.h"

namespace sinew::model {
namespace {

std::string lastSegment(std::string_view path) {
  const auto slash = path.find_last_of('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

std::vector<std::string> actuatorNamesOf(const Model& model) {
  std::vector<std::string> names;
  for (const Actuator* a : model.getActuators()) names.push_back(a->getName());
  return names;
}

/// Adds functions of time to controls: what PrescribedController and
/// ControlSetController build. Holds copies of the functions only.
class TimeFunctionsController final : public ControllerElement {
 public:
  struct Channel {
    const ControlledElement* element;
    std::unique_ptr<const sinew::Function> function;
  };
  TimeFunctionsController(std::string name, std::vector<Channel> channels)
      : ControllerElement(std::move(name)), channels_(std::move(channels)) {}

  void addInControls(const MultibodyTree&, const State& s, Vector& controls) const override {
    const double t[1] = {s.getTime()};
    for (const Channel& c : channels_) controls[c.element->getControlIndex()] += c.function->calcValue(t);
  }

 private:
  std::vector<Channel> channels_;
};

/// Calls a CustomController back (Controllers.h, "Lifetime").
class CustomControllerElement final : public ControllerElement {
 public:
  CustomControllerElement(const CustomController& controller, std::vector<Controller::BoundActuator> actuators)
      : ControllerElement(controller.getName()), controller_(controller), actuators_(std::move(actuators)) {}
  void setBuild(std::weak_ptr<const ModelBuild> build) { build_ = std::move(build); }

  void addInControls(const MultibodyTree&, const State& s, Vector& controls) const override {
    const std::shared_ptr<const ModelBuild> build = build_.lock();
    if (!build || build->stale)
      throw std::logic_error(
          "controller '" + getName() + "': its model was destroyed, rebuilt or changed structurally "
          "since this System was built; a CustomController calls into its model, so simulate a "
          "System only while its Model lives unchanged (call initSystem() again and use the new State)");
    ActuatorControls view(actuators_, controls);
    controller_.computeControls(s, view);
  }

 private:
  const CustomController& controller_;
  std::vector<Controller::BoundActuator> actuators_;
  std::weak_ptr<const ModelBuild> build_;
};

}  // namespace

// Controller -------------------------------------------------------------------------------------
Controller::Controller(std::string name) : Component(std::move(name)) {
  enabled_ = addProperty(Property::makeBool("enabled", true, "Whether the controller computes controls"));
  socketActuators_ = addProperty(Property::makeStringList(
      "socket_actuators", {}, "Paths of the actuators this controller controls"));
  actuatorList_ = addProperty(Property::makeStringList(
      "actuator_list", {}, "Names of the actuators this controller controls (ALL: every actuator)"));
}

void Controller::addActuator(const Actuator& actuator) {
  std::vector<std::string> paths = getStringList(socketActuators_);
  paths.push_back("/forceset/" + actuator.getName());
  setStringList(socketActuators_, std::move(paths));
}

void Controller::setActuatorNames(const std::vector<std::string>& names) {
  std::vector<std::string> paths;
  for (const std::string& n : names) paths.push_back(n.find('/') == std::string::npos ? "/forceset/" + n : n);
  setStringList(socketActuators_, std::move(paths));
  updProperty(actuatorList_).resetToDefault();
}

void Controller::setActuators(const std::vector<const Actuator*>& actuators) {
  std::vector<std::string> names;
  for (const Actuator* a : actuators) {
    if (!a) fail("setActuators: null actuator");
    names.push_back(a->getName());
  }
  setActuatorNames(names);
}

std::vector<std::string> Controller::getActuatorNames() const {
  std::vector<std::string> names;
  for (const std::string& path : getStringList(socketActuators_)) names.push_back(lastSegment(path));
  for (const std::string& name : getStringList(actuatorList_)) names.push_back(lastSegment(name));
  return names;
}

std::optional<Controller::BoundActuator> Controller::findActuator(const BuildContext& context,
                                                                  std::string_view name) {
  const std::string wanted = lastSegment(name);
  for (const auto& [actuator, element] : context.actuators)
    if (actuator->getName() == wanted) return BoundActuator{actuator, element};
  for (const Actuator* a : context.model().getActuators())  // in the model, applying no force
    if (a->getName() == wanted) return BoundActuator{a, nullptr};
  return std::nullopt;
}

std::vector<Controller::BoundActuator> Controller::resolveActuators(BuildContext& context) const {
  std::vector<std::string> names = getActuatorNames();
  if (std::find(names.begin(), names.end(), "ALL") != names.end()) {
    if (names.size() > 1) fail("lists ALL together with other actuators; give ALL alone, or names only");
    names = actuatorNamesOf(context.model());
  }
  std::vector<BoundActuator> bound;
  for (const std::string& name : names) {
    const std::optional<BoundActuator> a = findActuator(context, name);
    if (!a)
      fail("controls actuator '" + name + "', which the model does not have; its actuators: " +
           joined(actuatorNamesOf(context.model())));
    for (const BoundActuator& b : bound)
      if (b.actuator == a->actuator) fail("lists actuator '" + name + "' twice");
    if (!a->element)
      context.warn(describe() + ": actuator '" + name + "' does not apply force (appliesForce false); "
                   "the controller leaves it out");
    bound.push_back(*a);
  }
  return bound;
}

// PrescribedController -------------------------------------------------------------------------
PrescribedController::PrescribedController(std::string name) : ComponentBase(std::move(name)) {
  functions_ = addProperty(Property::makeObjectList(
      "ControlFunctions", "Function", "One function of time per actuator, in the actuators' order",
      "FunctionSet"));
  controlsFile_ = addProperty(Property::makeString(
      "controls_file", "", "A .sto whose columns, named by actuator, give controls of time"));
  interpolation_ = addProperty(Property::makeInt(
      "interpolation_method", 1, "For controls_file: 0 steps, 1 linear, 3, 5 or 7 GCV spline degree"));
}

int PrescribedController::getNumFunctions() const { return getProperty(functions_).getListSize(); }

const FunctionComponent& PrescribedController::getFunction(int i) const {
  return static_cast<const FunctionComponent&>(getProperty(functions_).getListItem(i));
}

void PrescribedController::prescribeControlForActuator(std::string_view actuator,
                                                       std::unique_ptr<FunctionComponent> function) {
  const std::vector<std::string> names = getActuatorNames();
  const auto it = std::find(names.begin(), names.end(), lastSegment(actuator));
  if (it == names.end()) {
    std::vector<std::string> paths = getStringList(socketActuators_);
    paths.push_back(actuator.find('/') == std::string_view::npos ? "/forceset/" + std::string(actuator)
                                                                 : std::string(actuator));
    setStringList(socketActuators_, std::move(paths));
    prescribeControlForActuator(static_cast<int>(names.size()), std::move(function));
    return;
  }
  prescribeControlForActuator(static_cast<int>(it - names.begin()), std::move(function));
}

void PrescribedController::prescribeControlForActuator(int index, std::unique_ptr<FunctionComponent> function) {
  if (!function) fail("prescribeControlForActuator: null function");
  const std::vector<std::string> names = getActuatorNames();
  const bool all = std::find(names.begin(), names.end(), "ALL") != names.end();  // count known at build
  if (index < 0 || (!all && index >= static_cast<int>(names.size())))
    fail("prescribeControlForActuator: actuator index " + std::to_string(index) + " out of range; it has " +
         std::to_string(names.size()) + " actuators");
  Property& functions = updProperty(functions_);
  if (index > functions.getListSize())
    fail("prescribeControlForActuator: actuator " + std::to_string(functions.getListSize()) +
         " has no function yet; functions follow the actuators' order, so prescribe it first");
  if (index < functions.getListSize()) functions.removeFromList(index);
  functions.insertIntoList(index, std::move(function));
  functions.setIsSet(true);
}

void PrescribedController::setControlsTable(sinew::Storage table) {
  table_ = std::make_shared<const sinew::Storage>(std::move(table));
}

void PrescribedController::validate() const {
  const int m = getInterpolationMethod();
  if (m != 0 && m != 1 && m != 3 && m != 5 && m != 7)
    failProperty("interpolation_method", "expected 0 (steps), 1 (linear), 3, 5 or 7 (GCV spline degree)");
}

std::unique_ptr<sinew::Function> PrescribedController::functionFromColumn(const sinew::Storage& table,
                                                                          int column) const {
  std::vector<double> x = table.getTimes(), y = table.getColumn(column);
  try {
    switch (getInterpolationMethod()) {
      case 0: return PiecewiseConstantFunction(std::move(x), std::move(y)).createFunction();
      case 1: return PiecewiseLinearFunction(std::move(x), std::move(y)).createFunction();
      default: return GCVSpline((getInterpolationMethod() + 1) / 2, std::move(x), std::move(y)).createFunction();
    }
  } catch (const std::invalid_argument& e) {
    fail("controls_file '" + getControlsFile() + "', column '" + table.getColumnLabel(column) + "': " + e.what());
  }
}

void PrescribedController::addToSystem(BuildContext& context) const {
  std::vector<BoundActuator> actuators = resolveActuators(context);
  std::vector<std::unique_ptr<sinew::Function>> functions;
  for (int i = 0; i < getNumFunctions(); ++i) {
    std::unique_ptr<sinew::Function> f = getFunction(i).createFunction();
    if (f->argumentSize() != 1)
      fail("function " + std::to_string(i) + " of ControlFunctions takes " + std::to_string(f->argumentSize()) +
           " arguments; a control is a function of time (one argument)");
    functions.push_back(std::move(f));
  }
  if (!getControlsFile().empty()) {
    std::shared_ptr<const sinew::Storage> table = table_;
    if (!table) {
      try {
        table = std::make_shared<const sinew::Storage>(sinew::Storage::read(getControlsFile()));
      } catch (const std::exception& e) {
        fail(std::string("cannot read its controls_file: ") + e.what());
      }
    }
    functions.resize(std::max(functions.size(), actuators.size()));
    for (int c = 0; c < table->getNumColumns(); ++c) {
      const std::string& label = table->getColumnLabel(c);
      const std::optional<BoundActuator> a = findActuator(context, label);
      if (!a) {
        context.warn(describe() + ": column '" + label + "' of controls_file '" + getControlsFile() +
                     "' names no actuator of the model; it is ignored");
        continue;
      }
      auto at = std::find_if(actuators.begin(), actuators.end(),
                             [&](const BoundActuator& b) { return b.actuator == a->actuator; });
      const size_t i = size_t(at - actuators.begin());
      if (at == actuators.end()) {
        actuators.push_back(*a);
        functions.emplace_back();
      }
      if (!functions[i]) functions[i] = functionFromColumn(*table, c);
    }
  }
  if (functions.size() != actuators.size())
    fail("has " + std::to_string(actuators.size()) + " actuators but " + std::to_string(functions.size()) +
         " functions in ControlFunctions; give one function of time per actuator, in the actuators' order");
  std::vector<TimeFunctionsController::Channel> channels;
  for (size_t i = 0; i < actuators.size(); ++i) {
    if (!functions[i])
      fail("actuator '" + actuators[i].actuator->getName() + "' has no function: ControlFunctions has " +
           std::to_string(getNumFunctions()) + " and controls_file '" + getControlsFile() +
           "' has no column for it");
    if (actuators[i].element) channels.push_back({actuators[i].element, std::move(functions[i])});
  }
  context.system().addController(std::make_unique<TimeFunctionsController>(getName(), std::move(channels)));
}

// ControlSetController ---------------------------------------------------------------------------
ControlSetController::ControlSetController(std::string name) : ComponentBase(std::move(name)) {
  controlsFile_ = addProperty(Property::makeString(
      "controls_file", "", "A ControlSet .xml or a .sto holding the controls to play back"));
}

const ControlSet& ControlSetController::getControlSet() const {
  if (!controls_) fail("has no ControlSet loaded; call setControlSet() (or initSystem() reads controls_file)");
  return *controls_;
}

ControlSet& ControlSetController::updControlSet() {
  if (!controls_) fail("has no ControlSet loaded; call setControlSet() (or initSystem() reads controls_file)");
  return *controls_;
}

ControlSet ControlSetController::loadControls() const {
  if (controls_) return *controls_;
  const std::string& file = getControlsFile();
  if (file.empty()) fail("has no controls: set controls_file (a ControlSet .xml or a .sto) or call setControlSet()");
  if (!file.ends_with(".sto") && !file.ends_with(".mot"))
    fail("controls_file '" + file + "' is a ControlSet XML file, which the modeling layer does not read "
         "(XML belongs to io/osim): read it with sinew::io::readControlSetFile() and pass it to "
         "setControlSet(), or load the model with sinew::io::readOsim(), which reads it");
  try {
    return ControlSet::fromStorage(sinew::Storage::read(file));
  } catch (const std::exception& e) {
    fail(std::string("cannot read its controls_file: ") + e.what());
  }
}

void ControlSetController::addToSystem(BuildContext& context) const {
  const ControlSet controls = loadControls();
  std::vector<BoundActuator> actuators = resolveActuators(context);
  std::vector<TimeFunctionsController::Channel> channels;
  for (int i = 0; i < controls.getNumControls(); ++i) {
    const ControlLinear& control = controls.getControl(i);
    const std::string actuator = control.getActuatorName();
    auto at = std::find_if(actuators.begin(), actuators.end(),
                           [&](const BoundActuator& b) { return b.actuator->getName() == actuator; });
    std::optional<BoundActuator> bound = at == actuators.end() ? findActuator(context, actuator)
                                                               : std::optional<BoundActuator>(*at);
    if (!bound)
      fail("control '" + control.getName() + "' of ControlSet '" + controls.getName() + "' names actuator '" +
           actuator + "', which the model does not have; its actuators: " +
           joined(actuatorNamesOf(context.model())));
    std::unique_ptr<sinew::Function> curve;
    try {
      curve = control.createCurve();
    } catch (const std::invalid_argument& e) {
      fail(std::string("ControlSet '") + controls.getName() + "': " + e.what());
    }
    if (bound->element) channels.push_back({bound->element, std::move(curve)});
  }
  context.system().addController(std::make_unique<TimeFunctionsController>(getName(), std::move(channels)));
}

// CustomController ----------------------------------------------------------------------------------
const Actuator& ActuatorControls::getActuator(int i) const {
  if (i < 0 || i >= size())
    throw std::out_of_range("ActuatorControls: actuator index " + std::to_string(i) +
                            " out of range; the controller has " + std::to_string(size()) + " actuators");
  return *actuators_[size_t(i)].actuator;
}

void ActuatorControls::add(int i, double value) {
  getActuator(i);  // range check
  if (const ControlledElement* e = actuators_[size_t(i)].element) controls_[e->getControlIndex()] += value;
}

void ActuatorControls::add(const Actuator& actuator, double value) {
  for (int i = 0; i < size(); ++i)
    if (actuators_[size_t(i)].actuator == &actuator) return add(i, value);
  throw std::invalid_argument("ActuatorControls: actuator '" + actuator.getName() +
                              "' is not one of this controller's actuators; add it with addActuator()");
}

void CustomController::addToSystem(BuildContext& context) const {
  auto& element = context.system().addController(
      std::make_unique<CustomControllerElement>(*this, resolveActuators(context)));
  context.whenBuilt.push_back(
      [&element](const std::shared_ptr<const ModelBuild>& build) { element.setBuild(build); });
}

}  // namespace sinew::model
