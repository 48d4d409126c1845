#pragma once
// The exception an Integrator throws when a simulation cannot go on. The message
// names the method, the time reached and the cause (for a non-finite value, the
// variable: "u[3] (body 'rod4', mobility 0) is NaN at t = 1.25"), and says what to try.
// After it is thrown the integrator's state is the last state it reached.
#include <stdexcept>
#include <string>

namespace sinew {

class IntegrationError : public std::runtime_error {
 public:
  enum class Kind {
    StepSizeUnderflow,  ///< "Unable to advance time past t = ...": the step fell below
                        ///< the resolution of t, or failed at the minimum step size
    NonFinite,          ///< a state variable or its time derivative is NaN or infinite
    TooManyFailures,    ///< too many consecutive rejected attempts
    StepLimit,          ///< the maximum number of steps was reached before the final time
    ProjectionFailure,  ///< a fixed-step method could not satisfy the constraints
  };

  IntegrationError(Kind kind, double time, const std::string& message)
      : std::runtime_error(message), kind_(kind), time_(time) {}

  Kind getKind() const { return kind_; }
  /// The last time the integrator reached (its state is left there).
  double getTime() const { return time_; }

 private:
  Kind kind_;
  double time_;
};

}  // namespace sinew
