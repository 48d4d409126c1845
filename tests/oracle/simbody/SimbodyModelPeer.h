#pragma once
// The Simbody side of the oracle, seen from Sinew's side: a plain description of a
// model (PeerModel, Eigen and std types only) and SimbodyModel, which builds it in
// Simbody 3.7 and answers forward dynamics, inverse dynamics and the mass matrix in
// Sinew's q and u layout. C++17 and free of Simbody types, so that C++20 code
// (tests/oracle/*.cpp, bench/*.cpp) can include it; tests/oracle/SimbodyModels.h
// translates a sinew::testing::ModelSpec into a PeerModel.
//
// Layout mapping. Simbody numbers q and u by tree level, Sinew by body index, so
// every call maps per body through Sinew's qStart/uStart (given in PeerBody) and
// Simbody's own first indices. Within a body the u have the same meaning in both
// engines for every kind (checked against Simbody's RigidBodyNodeSpec_*.h:
// Ball, Free and Ellipsoid u = w_FM in F, then v_FMo in F), and so do the q, except
// for the orientation of the Ball family, converted through a rotation matrix:
// Sinew's Ball/Free hold a quaternion, BallEuler/FreeEuler/Ellipsoid body-fixed XYZ
// angles; Simbody holds either for all of them at once (its useEulerAngles option).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sinew::oracle {

enum class PeerKind {
  Weld, Pin, Slider, Screw, Universal, Planar, Translation, Gimbal,
  Ball, BallEuler, Free, FreeEuler, Ellipsoid, FunctionBased,
};

/// f(x) and its partials, implemented on Sinew's side over a sinew::Function.
class PeerFunction {
 public:
  virtual ~PeerFunction() = default;
  virtual int argumentSize() const = 0;
  virtual int maxDerivativeOrder() const = 0;
  /// x has argumentSize() entries.
  virtual double value(const double* x) const = 0;
  /// d^k f / dx_c1 .. dx_ck with k = numComponents.
  virtual double derivative(const int* components, int numComponents, const double* x) const = 0;
};

/// One axis of a FunctionBased mobilizer (rotation1..3, translation1..3).
struct PeerAxis {
  std::shared_ptr<const PeerFunction> function;  ///< null: no displacement
  std::vector<int> coordinates;                  ///< one q index per argument
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

struct PeerFrame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

struct PeerBody {
  std::string name;
  int parent = 0;  ///< 0 = ground, else 1-based index into PeerModel::bodies
  PeerKind kind = PeerKind::Weld;
  double pitch = 0;                                  ///< Screw
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();   ///< Ellipsoid
  int numCoordinates = 0;                            ///< FunctionBased
  std::array<PeerAxis, 6> axes;                      ///< FunctionBased
  PeerFrame X_PF, X_BM;
  double mass = 0;
  Eigen::Vector3d p_BBc = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Bc_B = Eigen::Matrix3d::Zero();  ///< central inertia, in B
  /// Where this body's q and u start in Sinew's vectors, and how many there are.
  int qStart = 0, nq = 0, uStart = 0, nu = 0;
};

struct PeerModel {
  std::string name;
  std::vector<PeerBody> bodies;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  int nq = 0, nu = 0;  ///< Sinew's totals
  /// Simbody's modeling option for every Ball, Free and Ellipsoid at once.
  bool useEulerAngles = false;
};

/// A Simbody MultibodySystem built from a PeerModel, with one State.
class SimbodyModel {
 public:
  explicit SimbodyModel(const PeerModel& model);
  ~SimbodyModel();
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  /// Simbody's own counts (nq differs from Sinew's where the orientation
  /// parameterization differs).
  int simbodyNq() const;
  int simbodyNu() const;

  /// Sets Simbody's q and u from Sinew's (sizes PeerModel::nq and nu).
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& u);
  /// Forward dynamics with gravity: realize(Acceleration), udot in Sinew's layout.
  Eigen::VectorXd calcUDot() const;
  /// calcResidualForceIgnoringConstraints with the system's applied forces
  /// (gravity), for a udot in Sinew's layout; the result in Sinew's layout.
  Eigen::VectorXd calcResidualForce(const Eigen::VectorXd& udot) const;
  /// SimbodyMatterSubsystem::calcM, rows and columns in Sinew's layout.
  Eigen::MatrixXd calcM() const;

  /// Diagnostics for spec body b (1-based): pose, spatial velocity and
  /// acceleration ([angular; linear], in G) after the matching realization.
  PeerFrame getBodyTransform(int b) const;
  Eigen::Matrix<double, 6, 1> getBodyVelocity(int b) const;
  Eigen::Matrix<double, 6, 1> getBodyAcceleration(int b) const;

  struct Impl;
  /// For the benchmark peer (bench/simbody), which times Simbody's own calls.
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::oracle
