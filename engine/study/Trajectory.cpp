#include "engine/study/Trajectory.h"

#include <stdexcept>
#include <string>

namespace sinew {

void Trajectory::reset(int nqIn, int nuIn, int nzIn) {
  nq = nqIn;
  nu = nuIn;
  nz = nzIn;
  time.clear();
  q.clear();
  u.clear();
  z.clear();
}

void Trajectory::reserve(int rows) {
  time.reserve(rows);
  q.reserve(static_cast<std::size_t>(rows) * nq);
  u.reserve(static_cast<std::size_t>(rows) * nu);
  z.reserve(static_cast<std::size_t>(rows) * nz);
}

void Trajectory::append(const State& s) {
  if (s.nq() != nq || s.nu() != nu || s.nz() != nz)
    throw std::invalid_argument("Trajectory::append: the state has (nq, nu, nz) = (" +
                                std::to_string(s.nq()) + ", " + std::to_string(s.nu()) + ", " +
                                std::to_string(s.nz()) + "); expected (" + std::to_string(nq) +
                                ", " + std::to_string(nu) + ", " + std::to_string(nz) +
                                "); call reset() for this system");
  time.push_back(s.getTime());
  q.insert(q.end(), s.getQ().data(), s.getQ().data() + nq);
  u.insert(u.end(), s.getU().data(), s.getU().data() + nu);
  z.insert(z.end(), s.getZ().data(), s.getZ().data() + nz);
}

std::ptrdiff_t Trajectory::rowStart(int i, int width) const {
  if (i < 0 || i >= size())
    throw std::out_of_range("Trajectory: row " + std::to_string(i) + " is out of range; size " +
                            std::to_string(size()));
  return static_cast<std::ptrdiff_t>(i) * width;
}

}  // namespace sinew
