// The ODE robot must move as the kinematic model says when driven through the inverse
// kinematics (issue "Foundation": within 5% of the distance travelled and 0.05 rad).
#include <catch2/catch.hpp>

#include "serl/dynamics/kinematic_simulator.h"
#include "serl/dynamics/ode_simulator.h"
#include "serl/dynamics/twist_drive.h"

namespace serl {
namespace {

double PathLength(const std::vector<DriveSample>& samples) {
  double length = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    length += std::hypot(samples[k].state.pose.x_m - samples[k - 1].state.pose.x_m,
                         samples[k].state.pose.y_m - samples[k - 1].state.pose.y_m);
  }
  return length;
}

TEST_CASE("ODE agrees with the kinematic simulator over 5 s manoeuvres", "[dynamics][ode]") {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  const auto [name, V] = GENERATE(table<const char*, Twist2>({
      {"straight", {0.6, 0.0, 0.0}},
      {"crab", {0.0, -0.5, 0.0}},
      {"rotation in place", {0.0, 0.0, 1.2}},
      {"arc", {0.5, 0.0, 0.4}},
      {"crab arc", {-0.3, 0.4, -0.6}},
  }));
  INFO(name);
  OdeSimulator ode(robot);
  KinematicSimulator reference(robot);
  const auto ode_run = DriveTwist(ode, kinematics, V, 5.0, 0.05);
  const auto ref_run = DriveTwist(reference, kinematics, V, 5.0, 0.05);
  REQUIRE(ode.Healthy());
  const Pose2& a = ode_run.back().state.pose;
  const Pose2& b = ref_run.back().state.pose;
  const double travelled = PathLength(ref_run);
  INFO("ode " << a.x_m << " " << a.y_m << " " << a.theta_rad << ", kinematic " << b.x_m << " "
              << b.y_m << " " << b.theta_rad << ", travelled " << travelled);
  CHECK(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) <= 0.05 * std::max(travelled, 0.1));
  CHECK(std::abs(WrapAngle(a.theta_rad - b.theta_rad)) <= 0.05);
}

}  // namespace
}  // namespace serl
