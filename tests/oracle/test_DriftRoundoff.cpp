// RK-Merson's energy drift on the benchmark chain (rodChain(10), q = 0.5 rad on every
// joint, u = 0, 10 s, accuracy 1e-6): Sinew and Simbody take the same 3662 steps, so
// their drifts differ by roundoff only, amplified by the chain's chaotic motion. This
// test measures that noise: the drift from seven initial states that differ by at most
// 3 ulp in one angle, in both engines. Sinew's mean drift must be no worse than
// Simbody's mean (and each engine's spread tells how far a single run can be trusted).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "engine/integrators/RungeKuttaMersonIntegrator.h"
#include "engine/study/Manager.h"
#include "tests/models/TestModels.h"
#include "tests/oracle/SimbodyModels.h"
#include "tests/oracle/simbody/SimbodyIntegrationPeer.h"

namespace sinew::testing {
namespace {

constexpr double kAccuracy = 1e-6, kFinalTime = 10, kAngle = 0.5;

/// q = 0.5 everywhere, joint 4 moved by `ulps` units in the last place.
Vector initialQ(int nq, int ulps) {
  Vector q = Vector::Constant(nq, kAngle);
  for (int k = 0; k < std::abs(ulps); ++k) q[4] = std::nextafter(q[4], ulps > 0 ? 1.0 : 0.0);
  return q;
}

struct Drifts {
  std::vector<double> values;
  double mean() const {
    double sum = 0;
    for (double d : values) sum += d;
    return sum / values.size();
  }
};

TEST_CASE("RK-Merson drift on chain10 at 1e-6: Sinew's is no worse than Simbody's, beyond roundoff") {
  const ModelSpec spec = rodChain(10);
  const auto system = buildSystem(spec);
  const oracle::PeerModel peer = toPeerModel(spec, *system);
  Drifts sinewDrifts, simbodyDrifts;
  for (int ulps = -3; ulps <= 3; ++ulps) {
    State s = system->makeState();
    s.updQ() = initialQ(s.nq(), ulps);
    system->realize(s, Stage::Velocity);
    const double e0 = system->calcEnergy(s);
    RungeKuttaMersonIntegrator integrator(*system);
    integrator.setAccuracy(kAccuracy);
    Manager manager(*system, integrator);
    manager.setRecordTrajectory(false);
    State final = manager.integrate(s, kFinalTime);
    system->realize(final, Stage::Velocity);
    sinewDrifts.values.push_back(std::abs(system->calcEnergy(final) - e0) / std::abs(e0));

    oracle::SimbodyIntegrationPeer simbody(peer, {}, s.getQ(), s.getU());
    oracle::PeerIntegrationSettings settings;
    settings.accuracy = kAccuracy;
    settings.finalTime = kFinalTime;
    const oracle::PeerIntegrationResult r = simbody.runRungeKuttaMerson(settings);
    simbodyDrifts.values.push_back(std::abs(r.energyFinal - r.energyInitial) / std::abs(r.energyInitial));
    CHECK(manager.getStatistics().stepsTaken == r.stepsTaken);
  }
  for (std::size_t i = 0; i < sinewDrifts.values.size(); ++i)
    MESSAGE("ulps " << int(i) - 3 << ": drift Sinew " << sinewDrifts.values[i] << ", Simbody "
                    << simbodyDrifts.values[i]);
  MESSAGE("mean drift: Sinew " << sinewDrifts.mean() << ", Simbody " << simbodyDrifts.mean());
  CHECK(sinewDrifts.mean() <= simbodyDrifts.mean());
}

}  // namespace
}  // namespace sinew::testing
