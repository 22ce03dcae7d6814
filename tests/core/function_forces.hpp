#pragma once
// Actuator forces from any function of t, for the dynamics tests.
#include <functional>
#include <utility>

#include "hexaglide/dynamics/forward_dynamics.hpp"

namespace hexaglide::testing {

class FunctionForces final : public ActuatorForceProfile {
 public:
  explicit FunctionForces(std::function<Vector6(double)> f) : f_(std::move(f)) {}
  Vector6 forces(double t) override { return f_(t); }

 private:
  std::function<Vector6(double)> f_;
};

}  // namespace hexaglide::testing
