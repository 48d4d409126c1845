#include "contact/HuntCrossleyForce.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "contact/ContactKernels.h"
#include "contact/ContactTriangleMesh.h"

namespace sinew {
namespace {

using contact_detail::BodyMotion;
using PointContact = HuntCrossleyForce::PointContact;

double harmonicMean(double a, double b) { return a + b == 0 ? 0 : 2 * a * b / (a + b); }

// Sphere (centre p_GS, radius r) against the half-space H (geometry 1).
PointContact halfSpaceSphere(const Transform& X_GH, const Vec3& p_GS, double r) {
  PointContact c;
  c.normal = -X_GH.R().x();  // outward, toward the sphere
  const double height = c.normal.dot(p_GS - X_GH.p());
  c.depth = r - height;
  c.location = p_GS - (r - 0.5 * c.depth) * c.normal;
  c.radius = r;
  return c;
}

PointContact sphereSphere(const Vec3& p_GS1, double r1, const Vec3& p_GS2, double r2) {
  PointContact c;
  const Vec3 d = p_GS2 - p_GS1;
  const double distance = d.norm();
  if (distance == 0) return c;  // concentric: no direction
  c.normal = d / distance;
  c.depth = r1 + r2 - distance;
  c.location = p_GS1 + (r1 - 0.5 * c.depth) * c.normal;
  c.radius = r1 * r2 / (r1 + r2);
  return c;
}

// Sphere against mesh M (geometry 1): the nearest surface point Q and the
// signed distance of the centre.
PointContact meshSphere(const ContactTriangleMesh& mesh, const Transform& X_GM,
                        const Vec3& p_GS, double r) {
  PointContact c;
  const ContactTriangleMesh::NearestPoint q = mesh.findNearestPoint(X_GM.inverse() * p_GS);
  const Vec3 p_GQ = X_GM * q.p_MQ;
  const Vec3 d = p_GS - p_GQ;
  const double distance = d.norm();
  c.normal = distance > 0 ? Vec3((q.signedDistance < 0 ? -1.0 : 1.0) * d / distance)
                          : X_GM.rotate(mesh.getFaceNormal(q.face));
  c.depth = r - q.signedDistance;
  c.location = 0.5 * (p_GQ + p_GS - r * c.normal);
  c.radius = r;
  return c;
}

}  // namespace

HuntCrossleyForce::HuntCrossleyForce(std::string name, double transitionVelocity)
    : ForceElement(std::move(name)), transitionVelocity_(transitionVelocity) {
  requireTransitionVelocity(getName(), transitionVelocity);
}

int HuntCrossleyForce::add(Geometry geometry, const std::string& name) {
  if (built_) {
    throw std::logic_error(getName() + ": geometry '" + name +
                           "' added after the System was built; add it before buildSystem()");
  }
  requireValidMaterial(getName(), name, geometry.material);
  geometries_.push_back(std::move(geometry));
  return getNumGeometries() - 1;
}

int HuntCrossleyForce::addSphere(ContactSphere sphere, const ContactMaterial& material) {
  const std::string name = sphere.getName();
  return add({std::move(sphere), material}, name);
}
int HuntCrossleyForce::addHalfSpace(ContactHalfSpace halfSpace, const ContactMaterial& material) {
  const std::string name = halfSpace.getName();
  return add({std::move(halfSpace), material}, name);
}
int HuntCrossleyForce::addMesh(ContactMesh mesh, const ContactMaterial& material) {
  const std::string name = mesh.getName();
  return add({std::move(mesh), material}, name);
}

void HuntCrossleyForce::allocate(StateLayout& layout) {
  pairs_.clear();
  std::vector<ContactPairReport> reports;
  for (int i = 0; i < getNumGeometries(); ++i) {
    for (int j = i + 1; j < getNumGeometries(); ++j) {
      const bool iSphere = std::holds_alternative<ContactSphere>(geometries_[i].shape);
      const bool jSphere = std::holds_alternative<ContactSphere>(geometries_[j].shape);
      if ((!iSphere && !jSphere) || geometries_[i].body() == geometries_[j].body()) continue;
      // Geometry 1 is the half-space or mesh when there is one.
      const int g1 = iSphere ? j : i, g2 = iSphere ? i : j;
      pairs_.emplace_back(g1, g2);
      ContactPairReport& r = reports.emplace_back();
      r.geometry1 = g1;
      r.geometry2 = g2;
      r.body1 = geometries_[g1].body();
      r.body2 = geometries_[g2].body();
    }
  }
  reports_ = layout.addCacheEntry(getName() + " reports", Stage::Position, std::move(reports));
  built_ = true;
}

PointContact HuntCrossleyForce::findContact(int g1, int g2, const Transform& X_G1,
                                            const Transform& X_G2) const {
  const double r2 = std::get<ContactSphere>(geometries_[g2].shape).getRadius();
  const auto& shape1 = geometries_[g1].shape;
  if (std::holds_alternative<ContactHalfSpace>(shape1)) {
    return halfSpaceSphere(X_G1, X_G2.p(), r2);
  }
  if (const auto* sphere1 = std::get_if<ContactSphere>(&shape1)) {
    return sphereSphere(X_G1.p(), sphere1->getRadius(), X_G2.p(), r2);
  }
  return meshSphere(std::get<ContactMesh>(shape1).getMesh(), X_G1, X_G2.p(), r2);
}

void HuntCrossleyForce::calcForces(const MultibodyTree& tree, const State& s,
                                   ForceAccumulator& forces) const {
  std::vector<ContactPairReport>& reports = s.updCacheEntry(reports_);
  for (size_t i = 0; i < pairs_.size(); ++i) {
    const auto [g1, g2] = pairs_[i];
    const ContactMaterial& m1 = geometries_[g1].material;
    const ContactMaterial& m2 = geometries_[g2].material;
    ContactPairReport& r = reports[i];
    r.F_G1.setZero();
    r.F_G2.setZero();
    r.activeSprings = 0;
    r.potentialEnergy = 0;
    r.normalForce = 0;
    r.p_GP.setConstant(std::numeric_limits<double>::quiet_NaN());
    const Transform X_G1 = tree.getBodyTransform(s, r.body1) * geometries_[g1].X_BG();
    const Transform X_G2 = tree.getBodyTransform(s, r.body2) * geometries_[g2].X_BG();
    const PointContact c = findContact(g1, g2, X_G1, X_G2);
    if (!(c.depth > 0)) continue;
    const double k1 = std::pow(m1.stiffness, 2.0 / 3.0), k2 = std::pow(m2.stiffness, 2.0 / 3.0);
    if (k1 + k2 == 0) continue;
    const double s1 = k2 / (k1 + k2);
    const double k = k1 * s1;
    const double damping = m1.dissipation * s1 + m2.dissipation * (1 - s1);
    const Vec3 location = c.location + (c.depth * (0.5 - s1)) * c.normal;
    const double fH = (4.0 / 3.0) * k * c.depth * std::sqrt(c.radius * k * c.depth);
    r.potentialEnergy = 0.4 * fH * c.depth;
    const BodyMotion body1 = BodyMotion::of(tree, s, r.body1);
    const BodyMotion body2 = BodyMotion::of(tree, s, r.body2);
    const Vec3 v = body1.velocityOfPoint(location) - body2.velocityOfPoint(location);
    const double vNormal = v.dot(c.normal);
    const double f = fH * (1 + 1.5 * damping * vNormal);
    if (!(f > 0)) continue;
    Vec3 force = f * c.normal;
    const Vec3 vSlip = v - vNormal * c.normal;
    const double slipSpeed = vSlip.norm();
    if (slipSpeed != 0) {
      const double mu = contact_detail::frictionPerNormalForce(
          slipSpeed, transitionVelocity_, harmonicMean(m1.staticFriction, m2.staticFriction),
          harmonicMean(m1.dynamicFriction, m2.dynamicFriction),
          harmonicMean(m1.viscousFriction, m2.viscousFriction));
      force += (f * mu / slipSpeed) * vSlip;
    }
    r.F_G1 = body1.forceAt(location, -force);
    r.F_G2 = body2.forceAt(location, force);
    r.activeSprings = 1;
    r.normalForce = f;
    r.p_GP = location;
    forces.bodyForces_G[r.body1.value] += r.F_G1;
    forces.bodyForces_G[r.body2.value] += r.F_G2;
  }
}

double HuntCrossleyForce::calcPotentialEnergy(const MultibodyTree& tree, const State& s) const {
  double energy = 0;
  for (const auto& [g1, g2] : pairs_) {
    const Geometry& geometry1 = geometries_[g1];
    const Geometry& geometry2 = geometries_[g2];
    const PointContact c =
        findContact(g1, g2, tree.getBodyTransform(s, geometry1.body()) * geometry1.X_BG(),
                    tree.getBodyTransform(s, geometry2.body()) * geometry2.X_BG());
    if (!(c.depth > 0)) continue;
    const double k1 = std::pow(geometry1.material.stiffness, 2.0 / 3.0);
    const double k2 = std::pow(geometry2.material.stiffness, 2.0 / 3.0);
    if (k1 + k2 == 0) continue;
    const double k = k1 * k2 / (k1 + k2);
    energy += 0.4 * (4.0 / 3.0) * k * c.depth * std::sqrt(c.radius * k * c.depth) * c.depth;
  }
  return energy;
}

const std::vector<ContactPairReport>& HuntCrossleyForce::getPairReports(const State& s) const {
  s.requireStage(Stage::Dynamics, "HuntCrossleyForce::getPairReports");
  return s.getCacheEntry(reports_);
}

}  // namespace sinew
