#pragma once
// A recorded trajectory: times and the continuous variables at each, in flat arrays
// (row i of q is q[i*nq .. i*nq + nq), likewise u and z).
#include <vector>

#include "engine/state/State.h"

namespace sinew {

struct Trajectory {
  int nq = 0, nu = 0, nz = 0;
  std::vector<double> time;  ///< [size()]
  std::vector<double> q;     ///< [size() * nq]
  std::vector<double> u;     ///< [size() * nu]
  std::vector<double> z;     ///< [size() * nz]

  int size() const { return static_cast<int>(time.size()); }
  bool empty() const { return time.empty(); }
  /// Empties it and fixes the row sizes.
  void reset(int nqIn, int nuIn, int nzIn);
  void reserve(int rows);
  /// Appends s's time, q, u and z (sizes must match reset()).
  void append(const State& s);

  Eigen::Map<const Vector> getQ(int i) const { return {q.data() + rowStart(i, nq), nq}; }
  Eigen::Map<const Vector> getU(int i) const { return {u.data() + rowStart(i, nu), nu}; }
  Eigen::Map<const Vector> getZ(int i) const { return {z.data() + rowStart(i, nz), nz}; }

 private:
  std::ptrdiff_t rowStart(int i, int width) const;
};

}  // namespace sinew
