// Which motion request is in force (issue 17): priorities, holds that lapse, the profile's limits.
#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/controller/request_arbiter.hpp"

namespace poleguard {
namespace {

MotionRequest request(const std::string& source, int priority, std::int64_t utime, double v, double w = 0.0,
                      double hold_s = 0.3) {
  return {source, priority, utime, v, w, hold_s};
}

TEST(RequestArbiter, TheHighestPriorityHoldingRequestIsInForce) {
  RequestArbiter arbiter(ArbiterLimits{});
  EXPECT_FALSE(arbiter.inForce(0));  // nobody asked
  ASSERT_EQ(arbiter.offer(request("planner", 1, 0, 0.1), 0), "");
  ASSERT_EQ(arbiter.offer(request("teleop", 2, 100'000, -0.1, 0.5), 100'000), "");
  auto now = arbiter.inForce(200'000);
  ASSERT_TRUE(now);
  EXPECT_EQ(now->source, "teleop");
  EXPECT_DOUBLE_EQ(now->angular_radps, 0.5);
  // The planner, sending on, does not take over while teleop's request holds (until 0.4 s).
  ASSERT_EQ(arbiter.offer(request("planner", 1, 350'000, 0.1), 350'000), "");
  EXPECT_EQ(arbiter.inForce(400'000)->source, "teleop");
  // Teleop stops sending: its request lapses 0.3 s after it was sent, and the planner's is in force.
  EXPECT_EQ(arbiter.inForce(400'001)->source, "planner");
  // The planner stops too: nothing is in force 0.3 s after its last.
  EXPECT_TRUE(arbiter.inForce(650'000));
  EXPECT_FALSE(arbiter.inForce(650'001));
}

TEST(RequestArbiter, NoRequestIsFasterThanTheProfile) {
  ArbiterLimits limits;
  limits.max_linear_mps = 0.2;
  limits.max_angular_radps = 1.0;
  RequestArbiter arbiter(limits);
  ASSERT_EQ(arbiter.offer(request("teleop", 2, 0, 0.8, -3.0), 0), "");
  const auto now = arbiter.inForce(0);
  ASSERT_TRUE(now);
  EXPECT_DOUBLE_EQ(now->linear_mps, 0.2);
  EXPECT_DOUBLE_EQ(now->angular_radps, -1.0);
}

TEST(RequestArbiter, ABadRequestIsRefusedWithItsReasonAndChangesNothing) {
  RequestArbiter arbiter(ArbiterLimits{});
  ASSERT_EQ(arbiter.offer(request("teleop", 2, 1'000'000, 0.1), 1'000'000), "");
  EXPECT_NE(arbiter.offer(request("", 2, 1'000'000, 0.1), 1'000'000), "");
  EXPECT_NE(arbiter.offer(request("teleop", 2, 1'010'000, std::nan("")), 1'010'000).find("finite"), std::string::npos);
  EXPECT_NE(arbiter.offer(request("teleop", 2, 1'010'000, 0.1, 0.0, 0.0), 1'010'000).find("hold"), std::string::npos);
  EXPECT_NE(arbiter.offer(request("teleop", 2, 1'010'000, 0.1, 0.0, 5.0), 1'010'000).find("hold"), std::string::npos);
  EXPECT_NE(arbiter.offer(request("teleop", 2, 2'000'000, 0.1), 1'010'000).find("future"), std::string::npos);
  EXPECT_NE(arbiter.offer(request("teleop", 2, 900'000, -0.1), 1'010'000).find("older"), std::string::npos);
  const auto now = arbiter.inForce(1'100'000);
  ASSERT_TRUE(now);
  EXPECT_DOUBLE_EQ(now->linear_mps, 0.1);  // the good one still
}

}  // namespace
}  // namespace poleguard
