#include "contact/ContactGeometry.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contact/ContactTriangleMesh.h"

namespace sinew {

ContactSphere::ContactSphere(BodyIndex body, const Transform& X_BS, double radius,
                             std::string name)
    : body_(body), X_BS_(X_BS), radius_(radius), name_(std::move(name)) {
  if (!(radius > 0) || !std::isfinite(radius)) {
    std::ostringstream out;
    out << "ContactSphere '" << name_ << "': radius must be positive and finite; got " << radius;
    throw std::invalid_argument(out.str());
  }
}

ContactMesh::ContactMesh(BodyIndex body, const Transform& X_BM,
                         std::shared_ptr<const ContactTriangleMesh> mesh, std::string name)
    : body_(body), X_BM_(X_BM), mesh_(std::move(mesh)), name_(std::move(name)) {
  if (!mesh_) {
    throw std::invalid_argument("ContactMesh '" + name_ +
                                "': no mesh given; pass a ContactTriangleMesh");
  }
}

BodyIndex bodyOf(const ContactShape& shape) {
  return std::visit([](const auto& g) { return g.getBody(); }, shape);
}

BodyIndex ContactGeometryEntry::body() const { return bodyOf(shape); }

const Transform& ContactGeometryEntry::X_BG() const {
  return std::visit([](const auto& g) -> const Transform& { return g.getTransform(); }, shape);
}

void requireTransitionVelocity(const std::string& element, double transitionVelocity) {
  if (transitionVelocity > 0 && std::isfinite(transitionVelocity)) return;
  std::ostringstream out;
  out << element << ": transition velocity must be positive and finite; got "
      << transitionVelocity;
  throw std::invalid_argument(out.str());
}

void requireValidMaterial(const std::string& element, const std::string& geometry,
                          const ContactMaterial& m) {
  const std::pair<const char*, double> values[] = {{"stiffness", m.stiffness},
                                                   {"dissipation", m.dissipation},
                                                   {"static friction", m.staticFriction},
                                                   {"dynamic friction", m.dynamicFriction},
                                                   {"viscous friction", m.viscousFriction}};
  for (const auto& [what, value] : values) {
    if (value >= 0 && std::isfinite(value)) continue;
    std::ostringstream out;
    out << element << ", geometry '" << geometry << "': " << what
        << " must be finite and >= 0; got " << value;
    throw std::invalid_argument(out.str());
  }
}

}  // namespace sinew
