// A double pendulum of two uniform 1 m, 1 kg rods, released from rest at
// 90 and 45 degrees, integrated with fixed-step RK4. Prints its kinetic,
// potential and total energy every 0.5 s: the total should stay constant.
#include <cmath>
#include <cstdio>

#include "engine/forces/Gravity.h"
#include "engine/integrators/FixedStepIntegrator.h"
#include "engine/system/System.h"

using namespace sinew;

int main() {
  const MassProperties rod(1.0, Vec3(0, -0.5, 0), Inertia::thinRod(1.0, 1.0, Axis::Y));
  System system;
  MultibodyTree& tree = system.updTree();
  const BodyIndex upper = tree.addBody("upper", kGround, Transform(), PinMobilizer{}, Transform(), rod);
  tree.addBody("lower", upper, Transform(Vec3(0, -1, 0)), PinMobilizer{}, Transform(), rod);
  system.addForce<Gravity>(Vec3(0, -9.80665, 0));
  system.buildSystem();

  State state = system.makeState();
  state.updQ() << kPi / 2, -kPi / 4;
  FixedStepIntegrator integrator(system, FixedStepMethod::RungeKutta4);

  std::printf("%8s %14s %14s %14s\n", "time_s", "kinetic_J", "potential_J", "total_J");
  const double step = 1e-3, reportInterval = 0.5, finalTime = 10.0;
  for (int report = 0; report <= static_cast<int>(finalTime / reportInterval); ++report) {
    integrator.integrateTo(state, report * reportInterval, step);
    system.realize(state, Stage::Velocity);
    const double ke = system.calcKineticEnergy(state), pe = system.calcPotentialEnergy(state);
    std::printf("%8.2f %14.9f %14.9f %14.9f\n", state.getTime(), ke, pe, ke + pe);
  }
  return 0;
}
