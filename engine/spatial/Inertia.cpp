#include "engine/spatial/Inertia.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace sinew {
namespace {

std::string formatMatrix(const Mat33& I) {
  std::ostringstream out;
  out << "[" << I(0, 0) << " " << I(1, 1) << " " << I(2, 2) << " | " << I(0, 1) << " "
      << I(0, 2) << " " << I(1, 2) << "]";
  return out.str();
}

void requirePhysical(const Mat33& I, const std::string& context) {
  if (!I.allFinite())
    throw std::invalid_argument(context + ": inertia has non-finite entries " + formatMatrix(I) +
                                "; give finite moments and products");
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if (((I - I.transpose()).cwiseAbs().maxCoeff()) > 1e-12 * scale)
    throw std::invalid_argument(context + ": inertia matrix is not symmetric " +
                                formatMatrix(I) + "; use equal off-diagonal entries");
  const Vec3 principal = Eigen::SelfAdjointEigenSolver<Mat33>(I, Eigen::EigenvaluesOnly)
                             .eigenvalues();
  const double tolerance = 1e-10 * scale;
  if (principal.minCoeff() < -tolerance) {
    std::ostringstream out;
    out << context << ": inertia is not positive semi-definite; smallest principal moment "
        << principal.minCoeff() << " in " << formatMatrix(I)
        << "; check the signs of the products of inertia";
    throw std::invalid_argument(out.str());
  }
  for (int i = 0; i < 3; ++i) {
    const double others = principal.sum() - principal(i);
    if (principal(i) > others + tolerance) {
      std::ostringstream out;
      out << context << ": inertia violates the triangle inequality; principal moment "
          << principal(i) << " exceeds the sum of the other two " << others << " in "
          << formatMatrix(I) << "; no rigid body has this inertia";
      throw std::invalid_argument(out.str());
    }
  }
}

}  // namespace

Inertia::Inertia(double Ixx, double Iyy, double Izz, double Ixy, double Ixz, double Iyz) {
  I_ << Ixx, Ixy, Ixz, Ixy, Iyy, Iyz, Ixz, Iyz, Izz;
  requirePhysical(I_, "Inertia");
}

Inertia Inertia::fromMatrix(const Mat33& I, const std::string& context) {
  requirePhysical(I, context);
  return Inertia(0.5 * (I + I.transpose()), Trusted{});
}

Inertia Inertia::shiftedPointInertia(double mass, const Vec3& p) {
  return Inertia(mass * (p.squaredNorm() * Mat33::Identity() - p * p.transpose()), Trusted{});
}

Inertia Inertia::solidSphere(double mass, double radius) {
  const double I = 0.4 * mass * radius * radius;
  return Inertia(I, I, I);
}

Inertia Inertia::solidBox(double mass, const Vec3& h) {
  const Vec3 sq = h.cwiseProduct(h);
  const double k = mass / 3.0;
  return Inertia(k * (sq.y() + sq.z()), k * (sq.x() + sq.z()), k * (sq.x() + sq.y()));
}

Inertia Inertia::solidCylinderAlongY(double mass, double radius, double halfHeight) {
  const double axial = 0.5 * mass * radius * radius;
  const double transverse = mass * (3 * radius * radius + 4 * halfHeight * halfHeight) / 12.0;
  return Inertia(transverse, axial, transverse);
}

Inertia Inertia::thinRod(double mass, double length, Axis axis) {
  const double I = mass * length * length / 12.0;
  Vec3 moments = Vec3::Constant(I);
  moments(static_cast<int>(axis)) = 0;
  return Inertia(moments.x(), moments.y(), moments.z());
}

Inertia Inertia::shiftFromMassCenter(const Vec3& p_BcS, double mass) const {
  return Inertia(I_ + shiftedPointInertia(mass, p_BcS).I_, Trusted{});
}

Inertia Inertia::shiftToMassCenter(const Vec3& p_BcS, double mass) const {
  return fromMatrix(I_ - shiftedPointInertia(mass, p_BcS).I_, "Inertia::shiftToMassCenter");
}

Inertia Inertia::reexpress(const Rotation& R_AB) const {
  const Mat33& R = R_AB.matrix();
  return Inertia(R * I_ * R.transpose(), Trusted{});
}

MassProperties::MassProperties(double m, const Vec3& p, const Inertia& I)
    : mass(m), p_BBc(p), I_Bc_B(I) {
  if (!std::isfinite(m) || m < 0) {
    std::ostringstream out;
    out << "MassProperties: mass must be finite and non-negative; got " << m;
    throw std::invalid_argument(out.str());
  }
  if (!p.allFinite()) throw std::invalid_argument("MassProperties: mass center is not finite");
}

SpatialMat SpatialInertia::toMatrix() const {
  SpatialMat M;
  const Mat33 cx = mass * crossMatrix(c);
  M << I_O, cx, cx.transpose(), mass * Mat33::Identity();
  return M;
}

SpatialMat ArticulatedInertia::toMatrix() const {
  SpatialMat M;
  M << A, B, B.transpose(), C;
  return M;
}

ArticulatedInertia ArticulatedInertia::shiftedToParent(const Vec3& p) const {
  // phi P phi^T with phi = [1 px; 0 1] (see Spatial.h):
  //   A' = A + px B^T - B px - px C px,  B' = B + px C,  C' = C.
  // Products with px are column cross products: (px M).col(j) = p x M.col(j); and
  // since C is symmetric, px C px = (px C) px = -(px (px C)^T)^T.
  Mat33 pxC, pxBt, pxCpx;
  for (int j = 0; j < 3; ++j) {
    pxC.col(j) = p.cross(C.col(j));
    pxBt.col(j) = p.cross(B.row(j).transpose());
  }
  for (int j = 0; j < 3; ++j) pxCpx.row(j) = -p.cross(pxC.row(j).transpose()).transpose();
  ArticulatedInertia out;
  out.A = A + pxBt + pxBt.transpose() - pxCpx;
  out.B = B + pxC;
  out.C = C;
  return out;
}

}  // namespace sinew
