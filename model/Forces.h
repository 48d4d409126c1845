#pragma once
// Forces (category "Force"). Every one has appliesForce (true); a force that
// does not apply is left out of the built System.
//   PointToPointSpring     socket_body1, socket_body2, point1, point2 (0 0 0, in the
//                          socket frames), stiffness (1), rest_length (0)
//   SpringGeneralizedForce coordinate, stiffness (0), rest_length (0), viscosity (0):
//                          tau = -stiffness (q - rest_length) - viscosity u
//   BushingForce           socket_frame1, socket_frame2, frames, rotational_stiffness,
//                          translational_stiffness, rotational_damping,
//                          translational_damping (Vec3, 0): on the body-fixed X-Y-Z
//                          angles and translation of frame 2 in frame 1
//   CoordinateLimitForce   coordinate, upper_stiffness (1), upper_limit (0),
//                          lower_stiffness (1), lower_limit (0), damping (0.001),
//                          transition (0.1), compute_dissipation_energy (false; true
//                          is accepted with a warning, no dissipated-energy state yet).
//                          Rotational coordinates: limits and transition in degrees,
//                          stiffness in N m/deg, damping in N m s/deg (as OpenSim)
//   PrescribedForce        socket_frame, pointIsGlobal (false), forceIsGlobal (true),
//                          forceFunctions, pointFunctions, torqueFunctions (Set
//                          FunctionSet, 0 or 3 functions of time each)
//   ExternalForce          applied_to_body, force_expressed_in_body ("ground"),
//                          point_expressed_in_body ("ground"), force_identifier,
//                          point_identifier, torque_identifier, data_source_name;
//                          data columns <identifier>x|y|z, interpolated (GCVSpline,
//                          degree 5, as OpenSim; piecewise linear under 6 rows)
// ForceReporter columns (OpenSim 4's labels; forces and torques in ground):
//   PointToPointSpring     <name>.<body>.force.X|Y|Z, <name>.<body>.point.X|Y|Z per body
//   SpringGeneralizedForce <name>_Force
//   BushingForce           <name>.<frame>.force.X|Y|Z, .torque.X|Y|Z per frame: the
//                          spatial force on the frame's body about its origin
//   CoordinateLimitForce   <name>, PotentialEnergy
//   PrescribedForce        <frame or "ground" if forceIsGlobal>_<name>_fx|fy|fz, _px|py|pz
//                          (the point in the frame), _torque_x|y|z
//   ExternalForce          <applied_to_body>_<name>_Fx|Fy|Fz, _px|py|pz (the point in
//                          the applied body), _Tx|Ty|Tz
#include "model/BuildContext.h"
#include "model/Functions.h"

namespace sinew::model {

struct ModelBuild;

class Force : public Component {
 public:
  const char* category() const override { return "Force"; }
  bool getAppliesForce() const { return getBool(appliesForce_); }
  void setAppliesForce(bool a) { setBool(appliesForce_, a); }
  /// Adds the engine force element(s) (recording each with BuildContext::recordElement).
  virtual void addToSystem(BuildContext& context) const = 0;

  // Reporting (ForceReporter; OpenSim's Force::getRecordLabels/getRecordValues) ------
  /// The column labels of the values this force reports (none by default).
  virtual std::vector<std::string> getRecordLabels() const { return {}; }
  /// Appends one value per record label (after Model::initSystem(); realizes s to
  /// Dynamics). Allocates nothing when appendTo has the capacity.
  virtual void getRecordValues(const State& s, std::vector<double>& appendTo) const;

  /// What Model::initSystem() binds (internal): the build and the engine elements
  /// this force added, in the order it recorded them.
  struct ElementBinding {
    std::shared_ptr<const ModelBuild> build;
    std::vector<const ForceElement*> elements;
  };
  void bindElements(ElementBinding b) const { elements_.value = std::move(b); }

 protected:
  explicit Force(std::string name);
  /// The binding, checked against s (throws std::logic_error when the model was
  /// never built, changed since, or s is another build's); realizes s to `stage`.
  const ElementBinding& requireElements(const char* caller, const State& s,
                                        Stage stage = Stage::Dynamics) const;
  /// Element `i` of this force as E (throws std::logic_error when absent).
  template <class E>
  const E& boundElement(const char* caller, const State& s, int i = 0) const {
    return static_cast<const E&>(requireElement(caller, s, i));
  }
  int appliesForce_;

 private:
  const ForceElement& requireElement(const char* caller, const State& s, int i) const;
  mutable NotCopied<ElementBinding> elements_;
};

class PointToPointSpring final : public ComponentBase<PointToPointSpring, Force> {
 public:
  PointToPointSpring();
  PointToPointSpring(std::string name, std::string body1, const Vec3& point1, std::string body2,
                     const Vec3& point2, double stiffness, double restLength);
  const char* typeName() const override { return "PointToPointSpring"; }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

 private:
  int body1_, body2_, point1_, point2_, stiffness_, restLength_;
};

class SpringGeneralizedForce final : public ComponentBase<SpringGeneralizedForce, Force> {
 public:
  explicit SpringGeneralizedForce(std::string coordinate = {});
  const char* typeName() const override { return "SpringGeneralizedForce"; }
  void setStiffness(double k) { setDouble(stiffness_, k); }
  void setRestLength(double q0) { setDouble(restLength_, q0); }
  void setViscosity(double c) { setDouble(viscosity_, c); }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

 private:
  int coordinate_, stiffness_, restLength_, viscosity_;
};

class BushingForce final : public ComponentBase<BushingForce, Force> {
 public:
  BushingForce();
  BushingForce(std::string name, std::string frame1, std::string frame2,
               const Vec3& rotationalStiffness, const Vec3& translationalStiffness,
               const Vec3& rotationalDamping, const Vec3& translationalDamping);
  const char* typeName() const override { return "BushingForce"; }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

 private:
  int frame1_, frame2_, frames_, rotK_, transK_, rotC_, transC_;
};

class CoordinateLimitForce final : public ComponentBase<CoordinateLimitForce, Force> {
 public:
  CoordinateLimitForce();
  CoordinateLimitForce(std::string name, std::string coordinate, double upperLimit,
                       double upperStiffness, double lowerLimit, double lowerStiffness,
                       double damping, double transition);
  const char* typeName() const override { return "CoordinateLimitForce"; }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

 private:
  int coordinate_, upperK_, upper_, lowerK_, lower_, damping_, transition_, dissipation_;
};

class PrescribedForce final : public ComponentBase<PrescribedForce, Force> {
 public:
  PrescribedForce();
  explicit PrescribedForce(std::string name, std::string framePath = {});
  const char* typeName() const override { return "PrescribedForce"; }
  void setForceFunctions(std::unique_ptr<FunctionComponent> fx, std::unique_ptr<FunctionComponent> fy,
                         std::unique_ptr<FunctionComponent> fz);
  void setPointFunctions(std::unique_ptr<FunctionComponent> px, std::unique_ptr<FunctionComponent> py,
                         std::unique_ptr<FunctionComponent> pz);
  void setTorqueFunctions(std::unique_ptr<FunctionComponent> tx, std::unique_ptr<FunctionComponent> ty,
                          std::unique_ptr<FunctionComponent> tz);
  void setPointIsGlobal(bool g) { setBool(pointIsGlobal_, g); }
  void setForceIsGlobal(bool g) { setBool(forceIsGlobal_, g); }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

 private:
  int frame_, pointIsGlobal_, forceIsGlobal_, force_, point_, torque_;
};

/// Time series for an ExternalForce: row-major values, one row per time.
struct DataTable {
  std::vector<double> times;
  std::vector<std::string> labels;
  std::vector<double> values;  ///< times.size() x labels.size()
};

class ExternalForce final : public ComponentBase<ExternalForce, Force> {
 public:
  ExternalForce();
  explicit ExternalForce(std::string name);
  const char* typeName() const override { return "ExternalForce"; }
  void setAppliedToBody(std::string b) { setString(appliedTo_, std::move(b)); }
  void setForceExpressedInBody(std::string b) { setString(forceIn_, std::move(b)); }
  void setPointExpressedInBody(std::string b) { setString(pointIn_, std::move(b)); }
  void setForceIdentifier(std::string id) { setString(forceId_, std::move(id)); }
  void setPointIdentifier(std::string id) { setString(pointId_, std::move(id)); }
  void setTorqueIdentifier(std::string id) { setString(torqueId_, std::move(id)); }
  void setDataSourceName(std::string n) { setString(dataSource_, std::move(n)); }
  const std::string& getDataSourceName() const { return getString(dataSource_); }

  /// The data (kept with the component, copied with it; not a property).
  void setData(DataTable table);
  /// From any table with getTimes(), getColumnLabels() and getData() (row-major),
  /// e.g. sinew::Storage read from data_source_name (io/Storage.h).
  template <class Table>
  void setDataFrom(const Table& table) {
    setData(DataTable{table.getTimes(), table.getColumnLabels(), table.getData()});
  }
  bool hasData() const { return !data_.times.empty(); }
  const DataTable& getData() const { return data_; }
  void validate() const override;
  void addToSystem(BuildContext& context) const override;
  std::vector<std::string> getRecordLabels() const override;
  void getRecordValues(const State& s, std::vector<double>& appendTo) const override;

 private:
  int appliedTo_, forceIn_, pointIn_, forceId_, pointId_, torqueId_, dataSource_;
  DataTable data_;
};

}  // namespace sinew::model
