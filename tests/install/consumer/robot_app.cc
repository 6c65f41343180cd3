// Uses the installed serl: a policy file's actor on an observation, the kinematic model and the
// analytic controller, as a robot's control loop would. Prints one line; exits 0 on success.
// Usage: robot_app POLICY_FILE
#include <cstdio>
#include <fstream>
#include <sstream>

#include "serl/agents/analytic_controller.h"
#include "serl/agents/checkpoint.h"
#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/swerve_kinematics.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::ifstream in(argv[1], std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  serl::Policy policy = serl::ParsePolicyFile(bytes.str(), argv[1]);
  const Eigen::VectorXf observation = Eigen::VectorXf::Zero(policy.actor.inputs());
  const auto action = policy.actor.Forward(observation);

  const serl::RobotParams robot;
  const serl::SwerveKinematics kinematics(robot);
  const serl::WheelCommands forward = kinematics.ToWheelCommands({0.5, 0.0, 0.0}, {0, 0, 0, 0});
  const serl::AnalyticController controller(robot, serl::AnalyticGains{});
  const serl::Twist2 twist = controller.Twist(serl::Pose2{}, serl::Pose2{1.0, 0.0, 0.0});
  std::printf("actions=%d first=%.6f spin=%.3f twist_vx=%.3f\n", static_cast<int>(action.rows()),
              action(0, 0), forward[0].spin_rate_radps, twist.vx_mps);
  return action.rows() == 12 && forward[0].spin_rate_radps > 0.0 && twist.vx_mps > 0.0 ? 0 : 1;
}
