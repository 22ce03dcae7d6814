// The two force profiles of fd and path allocate nothing per evaluation: a simulation calls
// them four times a step.
#include <gtest/gtest.h>

#include "../core/allocation_counter.hpp"
#include "input/values.hpp"
#include "io/force_table.hpp"

namespace hexaglide::app {
namespace {

TEST(ForceProfileAllocations, ExpressionsAndTablesEvaluateWithoutAllocating) {
  ForceProfile expressions = ForceProfile::parse("[-4.905+sin(5*t) -4.905 max(t,1) exp(-t) 2^t mod(t,0.3)]");
  ForceTable table({0.0, 0.5, 1.0}, {Vector6::Zero(), Vector6::Ones(), Vector6::Zero()});
  ActuatorForceProfile* profiles[2] = {&expressions, &table};
  Vector6 sum = Vector6::Zero();
  const hexaglide::testing::AllocationCounter counter;
  for (ActuatorForceProfile* p : profiles)
    for (int k = 0; k < 1000; ++k) sum += p->forces(k * 1e-3);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

}  // namespace
}  // namespace hexaglide::app
