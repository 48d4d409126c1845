#pragma once
// An Observer sees a simulation's recorded states, in time order: begin() with the
// initial state, step() at every recorded time (the initial and the final time
// included), end() with the final state. Analyses and reporters implement it; the
// Manager calls it (Manager.h). The states are realized to Velocity at least; an
// observer may realize further (System::realize works on a const State).
#include "engine/state/State.h"

namespace sinew {

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void begin(const State&) {}
  virtual void step(const State&) {}
  virtual void end(const State&) {}
};

}  // namespace sinew
