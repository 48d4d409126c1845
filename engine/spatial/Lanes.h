#pragma once
// Padded spatial quantities for the articulated-body passes. A 3-vector sits in
// lanes 0..2 of four lanes whose lane 3 is zero, so that every column operation
// of a spatial vector or inertia is one AVX instruction instead of three scalar
// ones and the shuffles between them.
//
// Storage (the caches) always uses Lanes4, 32 bytes. The kernels compute in a
// register type L chosen per instruction set (engine/tree/KernelSet.h): Lanes4
// itself where AVX is enabled, Triple (three scalars) in the baseline set. Every
// helper is a template on L. Lane 3 stays zero: loads write it, and the lane-wise
// operations, the broadcasts (of lanes 0..2 only) and cross products (which
// keep lane 3 in place) never move anything into it.
#include <cstring>
#include <type_traits>

#include "engine/spatial/Inertia.h"
#include "engine/spatial/SmallKernels.h"

#if !defined(__GNUC__)
#error "engine/spatial/Lanes.h needs the GCC / Clang vector extension"
#endif

// The vector arguments of these always-inlined helpers never cross a call, so
// the compilers' note that their ABI differs between SSE2 and AVX code does not
// apply (the project's targets also pass -Wno-psabi).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sinew {

/// Four doubles (GCC / Clang vector extension): x, y, z and a zero pad.
using Lanes4 = double __attribute__((vector_size(32)));

/// Lanes4's value as three scalars, for the baseline set: without AVX the
/// compiler keeps 32-byte vectors in memory, and SSE2's two lanes fit a 3-vector
/// badly, while scalar code of this shape it vectorizes where it pays.
struct Triple {
  double x, y, z;
};
SINEW_ALWAYS_INLINE Triple operator+(const Triple& a, const Triple& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
SINEW_ALWAYS_INLINE Triple operator-(const Triple& a, const Triple& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
SINEW_ALWAYS_INLINE Triple operator*(const Triple& a, const Triple& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
SINEW_ALWAYS_INLINE Triple operator*(double s, const Triple& a) {
  return {s * a.x, s * a.y, s * a.z};
}

// Loads, stores and lane access, for each register type.
template <class L>
SINEW_ALWAYS_INLINE L lanes(double x, double y, double z) {
  // The pad is masked in last: a {z, 0} half compiles to a register-to-register
  // vmovq in a form Valgrind 3.19 cannot decode (callgrind measures the passes).
  if constexpr (std::is_same_v<L, Lanes4>) {
    using Bits4 = long long __attribute__((vector_size(32)));
    const Bits4 xyzz = reinterpret_cast<Bits4>(Lanes4{x, y, z, z});
    return reinterpret_cast<Lanes4>(xyzz & Bits4{-1, -1, -1, 0});
  } else {
    return Triple{x, y, z};
  }
}
/// v with its pad (lane 3) zero. Masked (one vandpd), not shuffled with a zero:
/// GCC makes that shuffle an extract, a vmovq and an insert.
SINEW_ALWAYS_INLINE Lanes4 zeroPad(const Lanes4& v) {
  using Bits4 = long long __attribute__((vector_size(32)));
  return reinterpret_cast<Lanes4>(reinterpret_cast<Bits4>(v) & Bits4{-1, -1, -1, 0});
}
template <class L>
SINEW_ALWAYS_INLINE L load3(const double* p) {
  return lanes<L>(p[0], p[1], p[2]);
}
/// p[0..2] where p[3] belongs to the same array (a column that another follows):
/// one unaligned load and a blend of the zero pad.
template <class L>
SINEW_ALWAYS_INLINE L load3Ahead(const double* p) {
  if constexpr (std::is_same_v<L, Lanes4>) {
    Lanes4 v;
    std::memcpy(&v, p, sizeof v);
    return zeroPad(v);
  } else {
    return load3<L>(p);
  }
}
/// p[0..2] where p[-1] belongs to the same array (the last column of one).
template <class L>
SINEW_ALWAYS_INLINE L load3Behind(const double* p) {
  if constexpr (std::is_same_v<L, Lanes4>) {
    Lanes4 v;
    std::memcpy(&v, p - 1, sizeof v);
    return __builtin_shufflevector(v, Lanes4{}, 1, 2, 3, 4);
  } else {
    return load3<L>(p);
  }
}
SINEW_ALWAYS_INLINE void store3(const Lanes4& v, double* p) {
  p[0] = v[0], p[1] = v[1], p[2] = v[2];
}
SINEW_ALWAYS_INLINE void store3(const Triple& v, double* p) { p[0] = v.x, p[1] = v.y, p[2] = v.z; }
/// The register value of a stored Lanes4.
template <class L>
SINEW_ALWAYS_INLINE L fromStorage(const Lanes4& v) {
  if constexpr (std::is_same_v<L, Lanes4>) {
    return v;
  } else {
    return Triple{v[0], v[1], v[2]};
  }
}
SINEW_ALWAYS_INLINE void toStorage(const Lanes4& v, Lanes4& out) { out = v; }
/// Triple leaves the pad alone: the baseline set never reads it, and storage
/// starts zeroed.
SINEW_ALWAYS_INLINE void toStorage(const Triple& v, Lanes4& out) {
  out[0] = v.x, out[1] = v.y, out[2] = v.z;
}
/// Lane i (< 3) of v in every lane.
template <int i>
SINEW_ALWAYS_INLINE Lanes4 broadcast(const Lanes4& v) {
  return __builtin_shufflevector(v, v, i, i, i, i);
}
template <int i>
SINEW_ALWAYS_INLINE Triple broadcast(const Triple& v) {
  const double b = i == 0 ? v.x : i == 1 ? v.y : v.z;
  return {b, b, b};
}
/// a x b; lane 3 stays a3 b3 - a3 b3 = 0.
SINEW_ALWAYS_INLINE Lanes4 cross(const Lanes4& a, const Lanes4& b) {
  const Lanes4 a_yzx = __builtin_shufflevector(a, a, 1, 2, 0, 3);
  const Lanes4 a_zxy = __builtin_shufflevector(a, a, 2, 0, 1, 3);
  const Lanes4 b_yzx = __builtin_shufflevector(b, b, 1, 2, 0, 3);
  const Lanes4 b_zxy = __builtin_shufflevector(b, b, 2, 0, 1, 3);
  return a_yzx * b_zxy - a_zxy * b_yzx;
}
SINEW_ALWAYS_INLINE Triple cross(const Triple& a, const Triple& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
SINEW_ALWAYS_INLINE double sum3(const Lanes4& v) { return v[0] + v[1] + v[2]; }
SINEW_ALWAYS_INLINE double sum3(const Triple& v) { return v.x + v.y + v.z; }
template <class L>
SINEW_ALWAYS_INLINE double dot(const L& a, const L& b) {
  return sum3(a * b);
}

/// The columns of M^T for a 3x3 M given by padded columns (its rows, padded).
SINEW_ALWAYS_INLINE void transpose(const Lanes4 (&m)[3], Lanes4 (&t)[3]) {
  const Lanes4 zero{};
  const Lanes4 t01lo = __builtin_shufflevector(m[0], m[1], 0, 4, 2, 6);  // m00 m01 m20 m21
  const Lanes4 t01hi = __builtin_shufflevector(m[0], m[1], 1, 5, 3, 7);  // m10 m11 0 0
  const Lanes4 t2lo = __builtin_shufflevector(m[2], zero, 0, 4, 2, 6);   // m02 0 m22 0
  const Lanes4 t2hi = __builtin_shufflevector(m[2], zero, 1, 5, 3, 7);   // m12 0 0 0
  t[0] = __builtin_shufflevector(t01lo, t2lo, 0, 1, 4, 5);
  t[1] = __builtin_shufflevector(t01hi, t2hi, 0, 1, 4, 5);
  t[2] = __builtin_shufflevector(t01lo, t2lo, 2, 3, 6, 7);
}

/// A spatial vector [w; v] as two padded 3-vectors.
template <class L>
struct SpatialOf {
  L w;  ///< angular part (or moment)
  L v;  ///< linear part (or force)
};
/// The stored form.
using SpatialLanes = SpatialOf<Lanes4>;

template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> operator+(const SpatialOf<L>& a, const SpatialOf<L>& b) {
  return {a.w + b.w, a.v + b.v};
}
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> operator-(const SpatialOf<L>& a, const SpatialOf<L>& b) {
  return {a.w - b.w, a.v - b.v};
}
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> operator*(double s, const SpatialOf<L>& a) {
  return {s * a.w, s * a.v};
}
template <class L>
SINEW_ALWAYS_INLINE double dot(const SpatialOf<L>& a, const SpatialOf<L>& b) {
  return sum3(a.w * b.w + a.v * b.v);
}
/// Force shift F_P = phi(p) F_B (see shiftForce in Spatial.h).
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> shiftForce(const SpatialOf<L>& F_B, const L& p_PB) {
  return {F_B.w + cross(p_PB, F_B.v), F_B.v};
}
/// Motion shift: the motion [w; v] of point B seen at point P, p_PB = B - P:
/// [w; v - w x p_PB] (see shiftVelocity in Spatial.h).
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> shiftMotion(const SpatialOf<L>& V_B, const L& p_PB) {
  return {V_B.w, V_B.v + cross(p_PB, V_B.w)};
}
/// Six contiguous doubles [w; v] (a SpatialVec, a column of H).
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> load6(const double* x) {
  return {load3Ahead<L>(x), load3Behind<L>(x + 3)};
}
template <class L>
SINEW_ALWAYS_INLINE void store6(const SpatialOf<L>& x, double* out) {
  store3(x.w, out);
  store3(x.v, out + 3);
}
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> fromStorage(const SpatialLanes& x) {
  return {fromStorage<L>(x.w), fromStorage<L>(x.v)};
}
template <class L>
SINEW_ALWAYS_INLINE void toStorage(const SpatialOf<L>& x, SpatialLanes& out) {
  toStorage(x.w, out.w);
  toStorage(x.v, out.v);
}

/// A symmetric 6x6 articulated-body inertia P = [A B; B^T C] stored whole, by
/// columns: col[j] is [A; B^T] column j and col[3 + j] is [B; C] column j
/// (j < 3). 48 doubles instead of the 27 of ArticulatedInertia, so that P x,
/// the shift phi P phi^T and a rank-1 downdate are column operations.
struct PaddedArticulatedInertia {
  SpatialLanes col[6];
};

/// Column j of P in registers.
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> column(const PaddedArticulatedInertia& P, int j) {
  return fromStorage<L>(P.col[j]);
}

/// P x = sum over k of col[k] x_k.
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> multiply(const PaddedArticulatedInertia& P,
                                          const SpatialOf<L>& x) {
  const L x0 = broadcast<0>(x.w), x1 = broadcast<1>(x.w), x2 = broadcast<2>(x.w);
  const L x3 = broadcast<0>(x.v), x4 = broadcast<1>(x.v), x5 = broadcast<2>(x.v);
  const SpatialOf<L> c0 = column<L>(P, 0), c1 = column<L>(P, 1), c2 = column<L>(P, 2);
  const SpatialOf<L> c3 = column<L>(P, 3), c4 = column<L>(P, 4), c5 = column<L>(P, 5);
  return {c0.w * x0 + c1.w * x1 + c2.w * x2 + c3.w * x3 + c4.w * x4 + c5.w * x5,
          c0.v * x0 + c1.v * x1 + c2.v * x2 + c3.v * x3 + c4.v * x4 + c5.v * x5};
}

/// P [a; 0] (an axis through Bo: the first three columns only).
template <class L>
SINEW_ALWAYS_INLINE SpatialOf<L> multiplyAngular(const PaddedArticulatedInertia& P, const L& a) {
  const L a0 = broadcast<0>(a), a1 = broadcast<1>(a), a2 = broadcast<2>(a);
  const SpatialOf<L> c0 = column<L>(P, 0), c1 = column<L>(P, 1), c2 = column<L>(P, 2);
  return {c0.w * a0 + c1.w * a1 + c2.w * a2, c0.v * a0 + c1.v * a1 + c2.v * a2};
}

/// Column j of [a]x for a padded a (lane 3 zero): a x e_j, from shuffles of a
/// and -a (a vector built from scalars and zeros can compile to a vmovq that
/// Valgrind 3.19 cannot decode, see lanes()).
template <int j>
SINEW_ALWAYS_INLINE Lanes4 crossMatrixColumn(const Lanes4& a) {
  const Lanes4 n = -a;  // lanes 4..7 below; the zeros come from a's lane 3
  if constexpr (j == 0) return __builtin_shufflevector(a, n, 3, 2, 5, 3);  // (0, az, -ay)
  if constexpr (j == 1) return __builtin_shufflevector(a, n, 6, 3, 0, 3);  // (-az, 0, ax)
  if constexpr (j == 2) return __builtin_shufflevector(a, n, 1, 4, 3, 3);  // (ay, -ax, 0)
}
template <int j>
SINEW_ALWAYS_INLINE Triple crossMatrixColumn(const Triple& a) {
  if constexpr (j == 0) return {0, a.z, -a.y};
  if constexpr (j == 1) return {-a.z, 0, a.x};
  if constexpr (j == 2) return {a.y, -a.x, 0};
}

/// m e_j, padded.
template <class L, int j>
SINEW_ALWAYS_INLINE L scaledUnit(double m) {
  if constexpr (std::is_same_v<L, Lanes4>) {
    return m * Lanes4{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0, 0.0};
  } else {
    return Triple{j == 0 ? m : 0.0, j == 1 ? m : 0.0, j == 2 ? m : 0.0};
  }
}

/// The columns of the spatial inertia M = [I_O, m [c]x; -m [c]x, m 1] (see SpatialInertia).
template <class L>
SINEW_ALWAYS_INLINE void spatialInertiaColumns(const SpatialInertia& M, SpatialOf<L> (&cols)[6]) {
  const double m = M.mass;
  const L mc = m * load3<L>(M.c.data());
  const L mcx0 = crossMatrixColumn<0>(mc), mcx1 = crossMatrixColumn<1>(mc),
          mcx2 = crossMatrixColumn<2>(mc);
  const L zero{};
  const double* I = M.I_O.data();  // column-major; symmetric, so columns = rows
  cols[0] = {load3Ahead<L>(I), zero - mcx0};
  cols[1] = {load3Ahead<L>(I + 3), zero - mcx1};
  cols[2] = {load3Behind<L>(I + 6), zero - mcx2};
  cols[3] = {mcx0, scaledUnit<L, 0>(m)};
  cols[4] = {mcx1, scaledUnit<L, 1>(m)};
  cols[5] = {mcx2, scaledUnit<L, 2>(m)};
}

/// P = M.
template <class L>
SINEW_ALWAYS_INLINE void setSpatialInertia(const SpatialInertia& M, PaddedArticulatedInertia& P) {
  SpatialOf<L> cols[6];
  spatialInertiaColumns<L>(M, cols);
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) toStorage(cols[j], P.col[j]);
}

/// out = M + Q.
template <class L>
SINEW_ALWAYS_INLINE void setSum(const SpatialInertia& M, const PaddedArticulatedInertia& Q,
                                PaddedArticulatedInertia& out) {
  SpatialOf<L> cols[6];
  spatialInertiaColumns<L>(M, cols);
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) toStorage(cols[j] + column<L>(Q, j), out.col[j]);
}

/// out += Q.
template <class L>
SINEW_ALWAYS_INLINE void accumulate(const PaddedArticulatedInertia& Q,
                                    PaddedArticulatedInertia& out) {
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) toStorage(column<L>(out, j) + column<L>(Q, j), out.col[j]);
}

// The baseline set's shift and downdate: scalar code, so they form only the 21
// unique entries of the symmetric result (A and C symmetric, the lower-left block
// B^T) and write each to where the whole-column layout holds it.
namespace scalar_detail {
/// out (+)= [A B; B^T C] from A's and C's upper triangles (a00 a01 a02 a11 a12
/// a22) and B.
template <bool accumulate>
SINEW_ALWAYS_INLINE void writeWhole(const double (&a)[6], const double (&B)[3][3],
                                    const double (&c)[6], PaddedArticulatedInertia& out) {
  constexpr int kUpper[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
#pragma GCC unroll 3
  for (int j = 0; j < 3; ++j)
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
      const double Aij = a[kUpper[i][j]], Cij = c[kUpper[i][j]];
      if constexpr (accumulate) {
        out.col[j].w[i] += Aij, out.col[j].v[i] += B[j][i];
        out.col[3 + j].w[i] += B[i][j], out.col[3 + j].v[i] += Cij;
      } else {
        out.col[j].w[i] = Aij, out.col[j].v[i] = B[j][i];
        out.col[3 + j].w[i] = B[i][j], out.col[3 + j].v[i] = Cij;
      }
    }
}

/// The shift of shiftInto (below), as ArticulatedInertia::shiftInto forms it.
template <bool accumulate>
SINEW_ALWAYS_INLINE void shiftInto(const PaddedArticulatedInertia& P, const Triple& p,
                                   PaddedArticulatedInertia& out, const SpatialInertia* M) {
  const auto A = [&P](int i, int j) { return P.col[j].w[i]; };
  const auto B = [&P](int i, int j) { return P.col[3 + j].w[i]; };
  const auto C = [&P](int i, int j) { return P.col[3 + j].v[i]; };
  const auto crossP = [&p](double x, double y, double z) {
    return Triple{p.y * z - p.z * y, p.z * x - p.x * z, p.x * y - p.y * x};
  };
  const Triple pxC[3] = {crossP(C(0, 0), C(0, 1), C(0, 2)), crossP(C(0, 1), C(1, 1), C(1, 2)),
                         crossP(C(0, 2), C(1, 2), C(2, 2))};
  double Bs[3][3], Y[3][3];  // B + [p]x C, and B + [p]x C / 2
  for (int j = 0; j < 3; ++j) {
    const double col[3] = {pxC[j].x, pxC[j].y, pxC[j].z};
    for (int i = 0; i < 3; ++i) {
      Bs[i][j] = B(i, j) + col[i];
      Y[i][j] = B(i, j) + 0.5 * col[i];
    }
  }
  // Rows of W = -Y [p]x, as vectors; A' = A + W + W^T.
  const Triple W0 = crossP(Y[0][0], Y[0][1], Y[0][2]);
  const Triple W1 = crossP(Y[1][0], Y[1][1], Y[1][2]);
  const Triple W2 = crossP(Y[2][0], Y[2][1], Y[2][2]);
  double a[6] = {A(0, 0) + 2 * W0.x, A(0, 1) + W0.y + W1.x, A(0, 2) + W0.z + W2.x,
                 A(1, 1) + 2 * W1.y, A(1, 2) + W1.z + W2.y, A(2, 2) + 2 * W2.z};
  double c[6] = {C(0, 0), C(0, 1), C(0, 2), C(1, 1), C(1, 2), C(2, 2)};
  if (!accumulate && M) {  // + [I_O, m [c]x; -m [c]x, m 1]
    const Mat33& I = M->I_O;
    const double m = M->mass, mx = m * M->c.x(), my = m * M->c.y(), mz = m * M->c.z();
    a[0] += I(0, 0), a[1] += I(0, 1), a[2] += I(0, 2);
    a[3] += I(1, 1), a[4] += I(1, 2), a[5] += I(2, 2);
    Bs[1][0] += mz, Bs[2][0] -= my, Bs[0][1] -= mz, Bs[2][1] += mx, Bs[0][2] += my,
        Bs[1][2] -= mx;
    c[0] += m, c[3] += m, c[5] += m;
  }
  writeWhole<accumulate>(a, Bs, c, out);
}

/// The downdate of downdate (below), P - g y^T, on the upper triangles of A and
/// C: the result of all of a joint's downdates is symmetric, so their upper
/// triangles determine it.
SINEW_ALWAYS_INLINE void downdate(const PaddedArticulatedInertia& P, const SpatialOf<Triple>& g,
                                  const SpatialOf<Triple>& y, PaddedArticulatedInertia& out) {
  const double gw[3] = {g.w.x, g.w.y, g.w.z}, gv[3] = {g.v.x, g.v.y, g.v.z};
  const double yw[3] = {y.w.x, y.w.y, y.w.z}, yv[3] = {y.v.x, y.v.y, y.v.z};
  double a[6], c[6], B[3][3];
  const int kPairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int k = 0; k < 6; ++k) {
    const int i = kPairs[k][0], j = kPairs[k][1];
    a[k] = P.col[j].w[i] - gw[i] * yw[j];
    c[k] = P.col[3 + j].v[i] - gv[i] * yv[j];
  }
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) B[i][j] = P.col[3 + j].w[i] - gw[i] * yv[j];
  writeWhole<false>(a, B, c, out);
}
}  // namespace scalar_detail

/// out = phi(p) P phi(p)^T (+ M when given), or out += phi(p) P phi(p)^T
/// (`accumulate`): the articulated inertia moved from the child's origin Bo to
/// its parent's Po (p = p_PoBo), [A', B'; B'^T, C] with B' = B + [p]x C and
/// A' = A + W + W^T, W = -(B + [p]x C / 2) [p]x (see ArticulatedInertia's
/// shift). Products with [p]x from the left are cross products, from the right
/// ([p]x's columns are (0, pz, -py), (-pz, 0, px), (py, -px, 0)) sums of two
/// scaled columns. The result is exactly symmetric when P is: B'^T is B'
/// transposed and W + W^T is summed before A is added, as the accuracy of an
/// ill-conditioned tree needs (the passes never read a half and trust the other).
template <class L, bool accumulate>
SINEW_ALWAYS_INLINE void shiftInto(const PaddedArticulatedInertia& P, const L& p,
                                   PaddedArticulatedInertia& out,
                                   const SpatialInertia* M = nullptr) {
  if constexpr (std::is_same_v<L, Triple>) {
    return scalar_detail::shiftInto<accumulate>(P, p, out, M);
  } else {
    const L px = broadcast<0>(p), py = broadcast<1>(p), pz = broadcast<2>(p);
    L Bs[3], W[3], Wt[3], BsT[3];
    for (int j = 0; j < 3; ++j) {
      const L pxC = cross(p, P.col[3 + j].v);
      Bs[j] = P.col[3 + j].w + pxC;
      W[j] = P.col[3 + j].w + 0.5 * pxC;  // Y for now
    }
    const L Y0 = W[0], Y1 = W[1], Y2 = W[2];
    W[0] = Y2 * py - Y1 * pz;  // -(Y [p]x), column by column
    W[1] = Y0 * pz - Y2 * px;
    W[2] = Y1 * px - Y0 * py;
    transpose(W, Wt);
    transpose(Bs, BsT);
    SpatialOf<L> Mcols[6];
    if (M) spatialInertiaColumns<L>(*M, Mcols);
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      SpatialOf<L> left{P.col[j].w + (W[j] + Wt[j]), BsT[j]};
      SpatialOf<L> right{Bs[j], P.col[3 + j].v};
      if constexpr (accumulate) {
        left = left + column<L>(out, j);
        right = right + column<L>(out, 3 + j);
      } else if (M) {
        left = left + Mcols[j];
        right = right + Mcols[3 + j];
      }
      toStorage(left, out.col[j]);
      toStorage(right, out.col[3 + j]);
    }
  }
}

/// out = P - g y^T, column by column (out may alias P): one term of a joint's
/// downdate, whose sum is symmetric (see symmetrize).
template <class L>
SINEW_ALWAYS_INLINE void downdate(const PaddedArticulatedInertia& P, const SpatialOf<L>& g,
                                  const SpatialOf<L>& y, PaddedArticulatedInertia& out) {
  if constexpr (std::is_same_v<L, Triple>) {
    return scalar_detail::downdate(P, g, y, out);
  } else {
    const L ys[6] = {broadcast<0>(y.w), broadcast<1>(y.w), broadcast<2>(y.w),
                     broadcast<0>(y.v), broadcast<1>(y.v), broadcast<2>(y.v)};
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j)
      out.col[j] = {P.col[j].w - g.w * ys[j], P.col[j].v - g.v * ys[j]};
  }
}

/// out = P - y y^T / D for one mobility (D = h^T y, DInv = 1 / D), exactly
/// symmetric when P is: entry (i, j) subtracts (y_i y_j) DInv.
template <class L>
SINEW_ALWAYS_INLINE void downdateOne(const PaddedArticulatedInertia& P, const SpatialOf<L>& y,
                                     double DInv, PaddedArticulatedInertia& out) {
  if constexpr (std::is_same_v<L, Triple>) {
    return scalar_detail::downdate(P, DInv * y, y, out);
  } else {
    const L ys[6] = {broadcast<0>(y.w), broadcast<1>(y.w), broadcast<2>(y.w),
                     broadcast<0>(y.v), broadcast<1>(y.v), broadcast<2>(y.v)};
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j)
      out.col[j] = {P.col[j].w - (y.w * ys[j]) * DInv, P.col[j].v - (y.v * ys[j]) * DInv};
  }
}

/// P = (P + P^T) / 2, exactly symmetric (after the downdates of a joint with
/// several mobilities, whose rounding leaves P+ a few ulps from symmetric).
/// The baseline set's downdates read and write symmetric entries already.
template <class L>
SINEW_ALWAYS_INLINE void symmetrize(PaddedArticulatedInertia& P) {
  if constexpr (!std::is_same_v<L, Triple>) {
    const Lanes4 A[3] = {P.col[0].w, P.col[1].w, P.col[2].w};
    const Lanes4 C[3] = {P.col[3].v, P.col[4].v, P.col[5].v};
    const Lanes4 B[3] = {P.col[3].w, P.col[4].w, P.col[5].w};
    const Lanes4 Z[3] = {P.col[0].v, P.col[1].v, P.col[2].v};  // B^T, up to rounding
    Lanes4 At[3], Ct[3], Zt[3], Bs[3], BsT[3];
    transpose(A, At);
    transpose(C, Ct);
    transpose(Z, Zt);
    for (int j = 0; j < 3; ++j) {
      P.col[j].w = (A[j] + At[j]) * 0.5;
      P.col[3 + j].v = (C[j] + Ct[j]) * 0.5;
      Bs[j] = (B[j] + Zt[j]) * 0.5;
      P.col[3 + j].w = Bs[j];
    }
    transpose(Bs, BsT);
    for (int j = 0; j < 3; ++j) P.col[j].v = BsT[j];
  }
}

/// The 6x6 matrix, for tests and checks.
inline SpatialMat toMatrix(const PaddedArticulatedInertia& P) {
  SpatialMat m;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 3; ++i) m(i, j) = P.col[j].w[i], m(3 + i, j) = P.col[j].v[i];
  return m;
}

}  // namespace sinew

#pragma GCC diagnostic pop
