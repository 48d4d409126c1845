#include "model/Muscles.h"

#include <cmath>
#include <stdexcept>

#include "model/Model.h"

namespace sinew::model {

// Muscle -------------------------------------------------------------------------------------
Muscle::Muscle(std::string name) : Actuator(std::move(name)) {}

void Muscle::addMuscleProperties() {
  path_ = addProperty(Property::makeObject("path", "GeometryPath", false,
                                           "The path of the muscle", XmlForm::NamedObject));
  updProperty(path_).setObject(std::make_unique<GeometryPath>());
  updProperty(path_).setIsSet(false);
  optimalForce_ = addProperty(Property::makeDouble("optimal_force", 1.0));
  maxIsometricForce_ = addProperty(Property::makeDouble("max_isometric_force", 1000.0, "N"));
  optimalFiberLength_ = addProperty(Property::makeDouble("optimal_fiber_length", 0.1, "m"));
  tendonSlackLength_ = addProperty(Property::makeDouble("tendon_slack_length", 0.2, "m"));
  pennation_ = addProperty(Property::makeDouble("pennation_angle_at_optimal", 0.0, "rad"));
  maxContractionVelocity_ = addProperty(Property::makeDouble(
      "max_contraction_velocity", 10.0, "Optimal fiber lengths per second"));
  ignoreTendonCompliance_ = addProperty(Property::makeBool("ignore_tendon_compliance", false));
  ignoreActivationDynamics_ = addProperty(Property::makeBool("ignore_activation_dynamics", false));
  defaultActivation_ = addProperty(Property::makeDouble("default_activation", 0.05));
  defaultFiberLength_ = addProperty(Property::makeDouble("default_fiber_length", 0.1, "m"));
}

bool Muscle::isA(std::string_view c) const { return c == "Muscle" || Actuator::isA(c); }

const GeometryPath& Muscle::getGeometryPath() const {
  return static_cast<const GeometryPath&>(getProperty(path_).getObject());
}

GeometryPath& Muscle::updGeometryPath() {
  return static_cast<GeometryPath&>(updProperty(path_).updObject());
}

void Muscle::validate() const {
  Actuator::validate();
  for (int p : {maxIsometricForce_, optimalFiberLength_, tendonSlackLength_, pennation_,
                maxContractionVelocity_, defaultActivation_, defaultFiberLength_})
    requireFinite(p);
  if (getBool(ignoreTendonCompliance_))
    failProperty("ignore_tendon_compliance", "rigid tendons are not supported yet; set it false");
  if (getBool(ignoreActivationDynamics_))
    failProperty("ignore_activation_dynamics",
                 "muscles without activation dynamics are not supported yet; set it false");
  if (getDefaultFiberLength() <= 0) failProperty("default_fiber_length", "must be positive");
  try {
    getGeometryPath().validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(describe() + ": " + e.what());
  }
}

void Muscle::addToSystem(BuildContext& context) const {
  validate();
  Thelen2003Model model = createMuscleModel();
  sinew::GeometryPath path = getGeometryPath().createPath(context, *this);
  auto& e = context.system().addForce<Thelen2003MuscleElement>(
      getName(), getControlRange(), context.tree(), std::move(path), std::move(model),
      "/forceset/" + getName() + "/",
      Thelen2003MuscleElement::Defaults{getDefaultActivation(), getDefaultFiberLength()});
  context.actuators.emplace_back(this, &e);
  context.recordElement(*this, e);
}

const Thelen2003MuscleElement& Muscle::element(const char* caller, const State& s) const {
  return static_cast<const Thelen2003MuscleElement&>(*requireBound(caller, s).element);
}

const Thelen2003MuscleElement& Muscle::realized(const char* caller, const State& s,
                                                Stage stage) const {
  const Binding& b = requireBound(caller, s);
  b.build->system->realize(s, stage);
  return static_cast<const Thelen2003MuscleElement&>(*b.element);
}

double Muscle::getActivation(const State& s) const {
  return element("getActivation", s).getActivation(s);
}
void Muscle::setActivation(State& s, double activation) const {
  element("setActivation", s).setActivation(s, activation);
}
double Muscle::getFiberLength(const State& s) const {
  return element("getFiberLength", s).getFiberLength(s);
}
void Muscle::setFiberLength(State& s, double fiberLength) const {
  element("setFiberLength", s).setFiberLength(s, fiberLength);
}
double Muscle::getLength(const State& s) const {
  return realized("getLength", s, Stage::Position).getPathLength(s);
}
double Muscle::getLengtheningSpeed(const State& s) const {
  return realized("getLengtheningSpeed", s, Stage::Velocity).getPathLengtheningSpeed(s);
}
const Thelen2003Result& Muscle::getEvaluation(const State& s) const {
  return realized("getEvaluation", s).getMuscleResult(s);
}
double Muscle::getTendonLength(const State& s) const { return getEvaluation(s).tendonLength; }
double Muscle::getPennationAngle(const State& s) const { return getEvaluation(s).pennationAngle; }
double Muscle::getNormalizedFiberLength(const State& s) const {
  return getEvaluation(s).normalizedFiberLength;
}
double Muscle::getFiberVelocity(const State& s) const { return getEvaluation(s).fiberVelocity; }
double Muscle::getTendonForce(const State& s) const { return getEvaluation(s).tendonForce; }
double Muscle::getFiberForce(const State& s) const { return getEvaluation(s).fiberForce; }
double Muscle::getActiveFiberForce(const State& s) const {
  return getEvaluation(s).activeFiberForce;
}
double Muscle::getPassiveFiberForce(const State& s) const {
  return getEvaluation(s).passiveFiberForce;
}
double Muscle::getActivationRate(const State& s) const {
  const Thelen2003MuscleElement& e = realized("getActivationRate", s, Stage::Velocity);
  return e.getModel().calcActivationRate(e.getControl(s), e.getActivation(s));
}

double Muscle::computeMomentArm(const State& s, const Coordinate& coordinate) const {
  const Binding& b = requireBound("computeMomentArm", s);
  b.build->system->realize(s, Stage::Position);
  const auto& e = static_cast<const Thelen2003MuscleElement&>(*b.element);
  return e.calcMomentArms(b.build->system->getTree(), s)[coordinate.getUIndex()];
}

void Muscle::computeEquilibrium(State& s) const {
  const Binding& b = requireBound("computeEquilibrium", s);
  realized("computeEquilibrium", s, Stage::Velocity).equilibrate(b.build->system->getTree(), s);
}

// Thelen2003Muscle ------------------------------------------------------------------------
Thelen2003Muscle::Thelen2003Muscle() : ComponentBase(std::string()) {
  addMuscleProperties();
  const Thelen2003Parameters d;
  e0T_ = addProperty(Property::makeDouble("FmaxTendonStrain", d.fmaxTendonStrain));
  e0M_ = addProperty(Property::makeDouble("FmaxMuscleStrain", d.fmaxMuscleStrain));
  gamma_ = addProperty(Property::makeDouble("KshapeActive", d.kShapeActive));
  kPE_ = addProperty(Property::makeDouble("KshapePassive", d.kShapePassive));
  af_ = addProperty(Property::makeDouble("Af", d.af));
  flen_ = addProperty(Property::makeDouble("Flen", d.flen));
  fvThreshold_ = addProperty(Property::makeDouble("fv_linear_extrap_threshold", d.fvLinearExtrapThreshold));
  maxPennation_ = addProperty(Property::makeDouble("maximum_pennation_angle", d.maximumPennationAngle));
  tauA_ = addProperty(Property::makeDouble("activation_time_constant", d.activationTimeConstant));
  tauD_ = addProperty(Property::makeDouble("deactivation_time_constant", d.deactivationTimeConstant));
  minActivation_ = addProperty(Property::makeDouble("minimum_activation", d.minimumActivation));
  setMinControl(d.minimumActivation);
  setMaxControl(1.0);
}

Thelen2003Muscle::Thelen2003Muscle(std::string name, double maxIsometricForce,
                                   double optimalFiberLength, double tendonSlackLength,
                                   double pennationAngle)
    : Thelen2003Muscle() {
  setName(std::move(name));
  setMaxIsometricForce(maxIsometricForce);
  setOptimalFiberLength(optimalFiberLength);
  setTendonSlackLength(tendonSlackLength);
  setPennationAngleAtOptimalFiberLength(pennationAngle);
}

void Muscle::fillCommonParameters(Thelen2003Parameters& p) const {
  p.maxIsometricForce = getMaxIsometricForce();
  p.optimalFiberLength = getOptimalFiberLength();
  p.tendonSlackLength = getTendonSlackLength();
  p.pennationAngleAtOptimal = getPennationAngleAtOptimalFiberLength();
}

Thelen2003Model Muscle::makeMuscleModel(const Thelen2003Parameters& p, Thelen2003Variant v) const {
  return Thelen2003Model(p, v, getName());  // its errors name the muscle and the property
}

Thelen2003Model Thelen2003Muscle::createMuscleModel() const {
  Thelen2003Parameters p;
  fillCommonParameters(p);
  p.maxContractionVelocity = getMaxContractionVelocity();
  p.fmaxTendonStrain = getDouble(e0T_);
  p.fmaxMuscleStrain = getDouble(e0M_);
  p.kShapeActive = getDouble(gamma_);
  p.kShapePassive = getDouble(kPE_);
  p.af = getDouble(af_);
  p.flen = getDouble(flen_);
  p.fvLinearExtrapThreshold = getDouble(fvThreshold_);
  p.maximumPennationAngle = getDouble(maxPennation_);
  p.activationTimeConstant = getDouble(tauA_);
  p.deactivationTimeConstant = getDouble(tauD_);
  p.minimumActivation = getDouble(minActivation_);
  if (getMinControl() < p.minimumActivation)
    failProperty("min_control", "must be at least minimum_activation (" +
                                    std::to_string(p.minimumActivation) + ")");
  return makeMuscleModel(p, Thelen2003Variant::Current);
}

// Thelen2003Muscle_Deprecated ---------------------------------------------------------------
Thelen2003Muscle_Deprecated::Thelen2003Muscle_Deprecated() : ComponentBase(std::string()) {
  addMuscleProperties();
  const Thelen2003Parameters d = Thelen2003Parameters::deprecatedDefaults();
  tauA_ = addProperty(Property::makeDouble("activation_time_constant", d.activationTimeConstant));
  tauD_ = addProperty(Property::makeDouble("deactivation_time_constant", d.deactivationTimeConstant));
  vmax_ = addProperty(Property::makeDouble("Vmax", d.maxContractionVelocity));
  vmax0_ = addProperty(Property::makeDouble("Vmax0", d.maxContractionVelocityAtLowActivation));
  e0T_ = addProperty(Property::makeDouble("FmaxTendonStrain", d.fmaxTendonStrain));
  e0M_ = addProperty(Property::makeDouble("FmaxMuscleStrain", d.fmaxMuscleStrain));
  gamma_ = addProperty(Property::makeDouble("KshapeActive", d.kShapeActive));
  kPE_ = addProperty(Property::makeDouble("KshapePassive", d.kShapePassive));
  damping_ = addProperty(Property::makeDouble("damping", d.damping));
  af_ = addProperty(Property::makeDouble("Af", d.af));
  flen_ = addProperty(Property::makeDouble("Flen", d.flen));
  setMinControl(0.0);
  setMaxControl(1.0);
}

Thelen2003Model Thelen2003Muscle_Deprecated::createMuscleModel() const {
  Thelen2003Parameters p = Thelen2003Parameters::deprecatedDefaults();
  fillCommonParameters(p);
  p.activationTimeConstant = getDouble(tauA_);
  p.deactivationTimeConstant = getDouble(tauD_);
  p.maxContractionVelocity = getDouble(vmax_);
  p.maxContractionVelocityAtLowActivation = getDouble(vmax0_);
  p.fmaxTendonStrain = getDouble(e0T_);
  p.fmaxMuscleStrain = getDouble(e0M_);
  p.kShapeActive = getDouble(gamma_);
  p.kShapePassive = getDouble(kPE_);
  p.damping = getDouble(damping_);
  p.af = getDouble(af_);
  p.flen = getDouble(flen_);
  return makeMuscleModel(p, Thelen2003Variant::Deprecated);
}

// equilibrateMuscles -------------------------------------------------------------------------
void equilibrateMuscles(const Model& model, State& s) {
  for (int i = 0; i < model.getNumForces(); ++i) {
    const Force& f = model.getForce(i);
    if (!f.isA("Muscle") || !f.getAppliesForce()) continue;
    static_cast<const Muscle&>(f).computeEquilibrium(s);
  }
}

}  // namespace sinew::model
