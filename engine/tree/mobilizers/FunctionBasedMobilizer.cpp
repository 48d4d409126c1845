#include "engine/tree/mobilizers/FunctionBasedMobilizer.h"

#include <cmath>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sinew {
namespace {

constexpr const char* kWhere = "FunctionBasedMobilizer: ";

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument(kWhere + message);
}

std::string countOf(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// v rotated by `angle` about the unit vector k (Rodrigues).
Vec3 rotated(const Vec3& k, double angle, const Vec3& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * k.cross(v) + ((1 - c) * k.dot(v)) * k;
}

// The argument vector x of a function: q gathered at the axis's coordinate indices.
template <class AxisData>
std::span<const double> gather(const AxisData& a, const double* q,
                               std::array<double, kMaxMobilities>& x) {
  for (int m = 0; m < a.numArguments; ++m) x[m] = q[a.coordinates[m]];
  return std::span<const double>(x.data(), static_cast<std::size_t>(a.numArguments));
}

}  // namespace

const char* FunctionBasedMobilizer::axisName(int axis) {
  static constexpr const char* kNames[kNumAxes] = {"rotation1",    "rotation2",    "rotation3",
                                                   "translation1", "translation2", "translation3"};
  return (axis >= 0 && axis < kNumAxes) ? kNames[axis] : "axis?";
}

std::array<FunctionBasedAxis, FunctionBasedMobilizer::kNumAxes> FunctionBasedMobilizer::unitAxes() {
  std::array<FunctionBasedAxis, kNumAxes> axes;
  for (int i = 0; i < kNumAxes; ++i) axes[i].axis = Vec3::Unit(i % 3);
  return axes;
}

FunctionBasedMobilizer::FunctionBasedMobilizer(
    int numCoordinates, const std::array<FunctionBasedAxis, kNumAxes>& axes)
    : n_(numCoordinates) {
  if (numCoordinates < 1 || numCoordinates > kMaxMobilities)
    fail("number of coordinates must be 1 to 6; got " + std::to_string(numCoordinates) +
         "; give between 1 and 6 coordinates (use a Weld for none)");
  for (int i = 0; i < kNumAxes; ++i) {
    const FunctionBasedAxis& given = axes[i];
    const std::string name = axisName(i);
    const int numIndices = static_cast<int>(given.coordinates.size());
    const double length = given.axis.norm();
    if (!(length > 0) || !std::isfinite(length)) {
      std::ostringstream out;
      out << name << " axis must be a non-zero finite direction; got (" << given.axis.x() << ", "
          << given.axis.y() << ", " << given.axis.z() << "); give the direction in F";
      fail(out.str());
    }
    if (!given.function) {
      if (numIndices != 0)
        fail(name + " has no function but " + countOf(numIndices, "coordinate index", "coordinate indices") +
             "; give a function of those coordinates, or no coordinates for a zero displacement");
    } else {
      const int numArguments = given.function->argumentSize();
      if (numArguments < 0 || numArguments > kMaxArguments)
        fail(name + " function takes " + countOf(numArguments, "argument", "arguments") +
             "; expected 0 to 6; use a function of at most 6 coordinates");
      if (numIndices != numArguments)
        fail(name + " function takes " + countOf(numArguments, "argument", "arguments") + "; got " +
             countOf(numIndices, "coordinate index", "coordinate indices") +
             "; give one coordinate per argument");
      if (given.function->maxDerivativeOrder() < 2)
        fail(name + " function has derivatives up to order " +
             std::to_string(given.function->maxDerivativeOrder()) +
             "; expected at least 2 (H and its rate need first and second partials); use a "
             "smoother function");
    }
    AxisData& a = axes_[i];
    a.function = given.function;
    a.numArguments = numIndices;
    a.direction = given.axis / length;
    for (int m = 0; m < numIndices; ++m) {
      const int c = given.coordinates[m];
      if (c < 0 || c >= numCoordinates)
        fail(name + " coordinate index " + std::to_string(c) + " (argument " + std::to_string(m) +
             ") is out of range; expected 0 to " + std::to_string(numCoordinates - 1) +
             " (the mobilizer has " + countOf(numCoordinates, "coordinate", "coordinates") +
             "); use indices within this mobilizer");
      a.coordinates[m] = c;
    }
  }
}

double FunctionBasedMobilizer::value(int axis, const double* q) const {
  const AxisData& a = axes_[axis];
  if (!a.function) return 0;
  std::array<double, kMaxArguments> x;
  return a.function->calcValue(gather(a, q, x));
}

// fdot = sum_m df/dx_m u[c_m].
double FunctionBasedMobilizer::rate(int axis, const double* q, const double* u) const {
  const AxisData& a = axes_[axis];
  if (!a.function) return 0;
  std::array<double, kMaxArguments> x;
  const std::span<const double> args = gather(a, q, x);
  double fdot = 0;
  for (int m = 0; m < a.numArguments; ++m) {
    const std::array<int, 1> component{m};
    fdot += a.function->calcDerivative(component, args) * u[a.coordinates[m]];
  }
  return fdot;
}

// sum_mn d2f/dx_m dx_n u[c_m] u[c_n], over m <= n using the symmetry of the Hessian.
double FunctionBasedMobilizer::bias(int axis, const double* q, const double* u) const {
  const AxisData& a = axes_[axis];
  if (!a.function) return 0;
  std::array<double, kMaxArguments> x;
  const std::span<const double> args = gather(a, q, x);
  double sum = 0;
  for (int m = 0; m < a.numArguments; ++m) {
    for (int k = m; k < a.numArguments; ++k) {
      const std::array<int, 2> components{m, k};
      const double weight = (k == m) ? 1.0 : 2.0;
      sum += weight * a.function->calcDerivative(components, args) * u[a.coordinates[m]] *
             u[a.coordinates[k]];
    }
  }
  return sum;
}

std::array<Vec3, 3> FunctionBasedMobilizer::rotationAxesInF(const double* q) const {
  const double f1 = value(0, q), f2 = value(1, q);
  const Vec3& a1 = axes_[0].direction;
  return {a1, rotated(a1, f1, axes_[1].direction),
          rotated(a1, f1, rotated(axes_[1].direction, f2, axes_[2].direction))};
}

Transform FunctionBasedMobilizer::calcX_FM(const double* q) const {
  const Rotation R_FM = Rotation::aboutDirection(axes_[0].direction, value(0, q)) *
                        Rotation::aboutDirection(axes_[1].direction, value(1, q)) *
                        Rotation::aboutDirection(axes_[2].direction, value(2, q));
  Vec3 p_FM = Vec3::Zero();
  for (int k = 0; k < 3; ++k) p_FM += value(3 + k, q) * axes_[3 + k].direction;
  return Transform(R_FM, p_FM);
}

// Column c_m of H gains (axis in F) * df_i/dx_m for every argument m of every axis i.
void FunctionBasedMobilizer::calcH_FM(const double* q, JointMatrix<Eigen::Dynamic>& H_FM) const {
  const std::array<Vec3, 3> e = rotationAxesInF(q);
  H_FM.setZero(6, n_);
  for (int i = 0; i < kNumAxes; ++i) {
    const AxisData& a = axes_[i];
    if (!a.function) continue;
    std::array<double, kMaxArguments> x;
    const std::span<const double> args = gather(a, q, x);
    const Vec3& direction = (i < 3) ? e[i] : a.direction;
    for (int m = 0; m < a.numArguments; ++m) {
      const std::array<int, 1> component{m};
      const double d = a.function->calcDerivative(component, args);
      H_FM.col(a.coordinates[m]).segment<3>(i < 3 ? 0 : 3) += d * direction;
    }
  }
}

// Rotations: sum e_i fbias_i plus the turning of e2 and e3 with the rotations before
// them; translations: sum b_k fbias_k (the b_k are fixed in F).
SpatialVec FunctionBasedMobilizer::calcHDotU_FM(const double* q, const double* u) const {
  const std::array<Vec3, 3> e = rotationAxesInF(q);
  const Vec3 w1 = rate(0, q, u) * e[0];
  const Vec3 w2 = rate(1, q, u) * e[1];
  const Vec3 w3 = rate(2, q, u) * e[2];
  Vec3 angularPart = w1.cross(w2) + (w1 + w2).cross(w3);
  for (int i = 0; i < 3; ++i) angularPart += bias(i, q, u) * e[i];
  Vec3 linearPart = Vec3::Zero();
  for (int k = 3; k < kNumAxes; ++k) linearPart += bias(k, q, u) * axes_[k].direction;
  return spatialVec(angularPart, linearPart);
}

}  // namespace sinew
