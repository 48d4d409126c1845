#include "engine/math/GCVSpline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "engine/math/PolynomialEval.h"

namespace sinew {
namespace {

// How the fit works. On piece k write s = sum_j a_j u^j, u = (t - x_k)/h_k, so
// a_j = s^(j)(x_k) h^j / j!. The unknowns are the knot derivatives of orders
// 1..m-1, scaled as z = s^(j) H^j / j! (H the mean spacing). With rho = h/H a
// piece's low half is L = (y_k, z_k1 rho, .., z_k,m-1 rho^(m-1)), its right-end
// data R likewise from knot k+1, and its high half a_m..a_2m-1 = P (L, R) for a
// constant m x 2m matrix P (Hermite interpolation of degree 2m-1). Each knot
// then gives m-1 equations in the derivative orders j = m..2m-2: continuity
// inside, vanishing at the two ends. The system is block tridiagonal with
// (m-1)-blocks; it is row-equilibrated and solved by sparse LU.

double binomial(int k, int j) {
  if (j < 0 || j > k) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= j; ++i) c = c * (k - j + i) / i;
  return c;
}

// P: rows j - m (j = m..2m-1) give a_j from v = (L_0..L_{m-1}, R_0..R_{m-1}).
// The right-end conditions sum_k C(k, i) a_k = R_i (i < m) fix a_m..a_2m-1.
Eigen::MatrixXd hermiteHigh(int m) {
  Eigen::MatrixXd A(m, m), low(m, m);
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < m; ++k) {
      A(i, k) = binomial(m + k, i);
      low(i, k) = binomial(k, i);
    }
  const Eigen::MatrixXd G = A.inverse();
  Eigen::MatrixXd P(m, 2 * m);
  P << -G * low, G;
  return P;
}

// Q: rows j - m (j = m..2m-2) give the scaled right-end derivative
// r_j = sum_k C(k, j) a_k = s^(j)(x_{k+1}) h^j / j! from v.
Eigen::MatrixXd hermiteRightEnd(int m, const Eigen::MatrixXd& P) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(m - 1, m);
  for (int j = m; j <= 2 * m - 2; ++j)
    for (int k = 0; k < m; ++k) C(j - m, k) = binomial(m + k, j);
  return C * P;
}

struct Assembly {
  int m, q;  // q = m - 1 unknowns per knot
  const std::vector<double>& x;
  const std::vector<double>& y;
  double H;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs;

  double rho(int k) const { return (x[k + 1] - x[k]) / H; }

  // Adds scale * row . v(piece k) to equation `row`, known y's to the rhs.
  void addPiece(int row, int k, const Eigen::RowVectorXd& coef, double scale) {
    const double r = rho(k);
    for (int half = 0; half < 2; ++half) {
      const int knot = k + half;
      rhs(row) -= scale * coef(half * m) * y[knot];
      for (int j = 1; j < m; ++j)
        entries.emplace_back(row, knot * q + j - 1, scale * coef(half * m + j) * std::pow(r, j));
    }
  }
};

// Knot derivatives z (see the top of the file), or empty for m = 1.
Eigen::VectorXd solveKnotDerivatives(int m, const std::vector<double>& x,
                                     const std::vector<double>& y, const Eigen::MatrixXd& P,
                                     double H) {
  const int q = m - 1, n = static_cast<int>(x.size());
  if (q == 0) return Eigen::VectorXd();
  const Eigen::MatrixXd Q = hermiteRightEnd(m, P);
  Assembly s{m, q, x, y, H, {}, Eigen::VectorXd::Zero(n * q)};
  for (int j = m; j <= 2 * m - 2; ++j) {
    const int e = j - m;
    s.addPiece(e, 0, P.row(e), 1.0);  // s^(j)(x_0) = 0
    for (int i = 1; i + 1 < n; ++i) {  // s^(j) continuous at x_i
      s.addPiece(i * q + e, i - 1, Q.row(e), std::pow(s.rho(i - 1), -j));
      s.addPiece(i * q + e, i, P.row(e), -std::pow(s.rho(i), -j));
    }
    s.addPiece((n - 1) * q + e, n - 2, Q.row(e), 1.0);  // s^(j)(x_{n-1}) = 0
  }
  Eigen::SparseMatrix<double> A(n * q, n * q);
  A.setFromTriplets(s.entries.begin(), s.entries.end());
  Eigen::VectorXd rowMax = Eigen::VectorXd::Zero(n * q);
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it)
      rowMax(it.row()) = std::max(rowMax(it.row()), std::abs(it.value()));
  const Eigen::VectorXd scale = rowMax.cwiseInverse();
  A = scale.asDiagonal() * A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  Eigen::VectorXd z;
  if (lu.info() == Eigen::Success) z = lu.solve(scale.cwiseProduct(s.rhs));
  if (lu.info() != Eigen::Success || !z.allFinite())
    throw std::invalid_argument("GCVSpline: the spline system is singular; got " +
                                std::to_string(n) +
                                " points, expected a solvable fit; check x for nearly "
                                "repeated values");
  return z;
}

}  // namespace

GCVSpline::GCVSpline(int halfOrder, std::vector<double> x, std::vector<double> y,
                     std::vector<double> weights, double errorVariance)
    : m_(halfOrder), x_(std::move(x)), y_(std::move(y)), w_(std::move(weights)),
      errorVariance_(errorVariance) {
  if (w_.empty()) w_.assign(x_.size(), 1.0);
  validate();
  fit();
}

GCVSpline::GCVSpline(std::vector<double> x, std::vector<double> y)
    : GCVSpline(kDefaultHalfOrder, std::move(x), std::move(y)) {}

void GCVSpline::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("GCVSpline: " + what); };
  if (m_ < 1 || m_ > 4)
    fail("half_order must be 1..4; got " + std::to_string(m_) +
         ", expected 1 (linear) to 4 (heptic); 3 gives OpenSim's quintic");
  requireKnots("GCVSpline", x_, y_, 2 * m_);
  if (w_.size() != x_.size())
    fail("weights must have one entry per point; got " + std::to_string(w_.size()) +
         ", expected " + std::to_string(x_.size()) + "; omit weights for all 1");
  requireAllFinite("GCVSpline", "weights", w_);
  for (std::size_t i = 0; i < w_.size(); ++i)
    if (!(w_[i] > 0.0)) {
      std::ostringstream msg;
      msg << "weights must be positive; got weights[" << i << "] = " << w_[i]
          << ", expected > 0; drop the point instead";
      fail(msg.str());
    }
  requireFinite("GCVSpline", "error_variance", errorVariance_);
  if (errorVariance_ != 0.0) {
    std::ostringstream msg;
    msg << "error_variance " << errorVariance_ << " is not supported; got "
        << (errorVariance_ < 0 ? "a GCV fit (< 0)" : "a smoothing fit (> 0)")
        << ", expected 0 (interpolating spline); resample the data and use 0";
    fail(msg.str());
  }
}

void GCVSpline::fit() {
  const int m = m_, q = m - 1, n = static_cast<int>(x_.size()), w = 2 * m;
  const double H = (x_.back() - x_.front()) / (n - 1);
  const Eigen::MatrixXd P = hermiteHigh(m);
  const Eigen::VectorXd z = solveKnotDerivatives(m, x_, y_, P, H);
  auto knotDerivative = [&](int knot, int j) { return z(knot * q + j - 1); };  // scaled
  a_.assign(static_cast<std::size_t>((n - 1) * w), 0.0);
  invH_.resize(static_cast<std::size_t>(n - 1));
  for (int k = 0; k + 1 < n; ++k) {
    const double rho = (x_[k + 1] - x_[k]) / H;
    Eigen::VectorXd v(w);  // (L, R) of piece k
    v(0) = y_[k];
    v(m) = y_[k + 1];
    for (int j = 1; j < m; ++j) {
      v(j) = knotDerivative(k, j) * std::pow(rho, j);
      v(m + j) = knotDerivative(k + 1, j) * std::pow(rho, j);
    }
    Eigen::Map<Eigen::VectorXd> piece(a_.data() + k * w, w);
    piece << v.head(m), P * v;
    invH_[k] = 1.0 / (x_[k + 1] - x_[k]);
  }
  before_.assign(static_cast<std::size_t>(m), y_.front());
  after_.assign(static_cast<std::size_t>(m), y_.back());
  for (int j = 1; j < m; ++j) {  // s^(j)/j! = z H^-j
    before_[j] = knotDerivative(0, j) / std::pow(H, j);
    after_[j] = knotDerivative(n - 1, j) / std::pow(H, j);
  }
}

double GCVSpline::evaluate(int order, double t) const {
  if (t < x_.front()) return evalPolynomial(before_, order, t - x_.front());
  if (t >= x_.back()) return evalPolynomial(after_, order, t - x_.back());
  if (order >= 2 * m_) return 0.0;
  const auto k = static_cast<std::size_t>(findInterval(x_, t));
  const std::span<const double> piece(a_.data() + k * 2 * m_, 2 * m_);
  return evalPolynomial(piece, order, (t - x_[k]) * invH_[k]) * std::pow(invH_[k], order);
}

double GCVSpline::value(double x) const { return evaluate(0, x); }

double GCVSpline::derivative(int order, double x) const {
  requireDerivativeOrder("GCVSpline", order);
  return evaluate(order, x);
}

std::unique_ptr<Function> GCVSpline::clone() const { return std::make_unique<GCVSpline>(*this); }

}  // namespace sinew
