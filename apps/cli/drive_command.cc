// serl drive: drive a simulated robot with a constant body twist through the inverse kinematics.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "serl/cli/cli_options.h"
#include "serl/dynamics/kinematic_simulator.h"
#include "serl/dynamics/twist_drive.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"
#include "serl/io/sim_kind.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl drive --twist VX,VY,W [--sim ode|kinematic] [--seconds T] [--robot FILE] "
    "[--csv FILE]\n"
    "Drives the robot from rest at the origin with a constant body twist (m/s, m/s, rad/s),\n"
    "solving the inverse kinematics every 50 ms, and prints the final pose of the chosen\n"
    "simulator beside the kinematic simulator's and the exact constant-twist pose.";

std::string TrajectoryCsv(const std::vector<DriveSample>& samples) {
  std::ostringstream out;
  out << std::setprecision(10) << "t,x,y,theta,vx,vy,omega";
  for (std::string_view w : kWheelNames) {
    out << ",steer_cmd_" << w << ",spin_cmd_" << w << ",steer_" << w << ",spin_" << w;
  }
  out << "\n";
  for (const DriveSample& s : samples) {
    out << s.t_s << "," << s.state.pose.x_m << "," << s.state.pose.y_m << ","
        << s.state.pose.theta_rad << "," << s.state.twist.vx_mps << "," << s.state.twist.vy_mps
        << "," << s.state.twist.omega_radps;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      out << "," << s.commands[i].steer_rad << "," << s.commands[i].spin_rate_radps << ","
          << s.state.wheels[i].steer_rad << "," << s.state.wheels[i].spin_rate_radps;
    }
    out << "\n";
  }
  return out.str();
}

void PrintPose(const char* label, const Pose2& p) {
  std::printf("  %-26s %9.4f %9.4f %9.4f\n", label, p.x_m, p.y_m, p.theta_rad);
}

}  // namespace

int RunDrive(const CommandArgs& args) {
  return RunGuarded("drive", [&] {
    std::string sim_name, twist_text, robot_path, csv_path;
    double seconds = 5.0;
    po::options_description options("options");
    options.add_options()("twist", po::value(&twist_text)->required(),
                          "body twist VX,VY,W (m/s, m/s, rad/s)")(
        "sim", po::value(&sim_name)->default_value("ode"), "simulator: ode or kinematic")(
        "seconds", po::value(&seconds)->default_value(5.0), "how long to drive (s)")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "robot file")("csv", po::value(&csv_path), "write the trajectory to this CSV file");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    if (!csv_path.empty()) RequireOutputFile("csv", csv_path);
    RequireOptionInRange("seconds", seconds, 0.05, 3600.0);

    const RobotParams robot = LoadRobotFile(robot_path);
    const SwerveKinematics kinematics(robot);
    const Twist2 asked = ParseTwist(twist_text, "--twist");
    const Twist2 twist = kinematics.Desaturate(asked);
    constexpr double kControlDt_s = 0.05;
    std::printf("robot %s (%s), twist %.3f %.3f %.3f", robot.name.c_str(), robot_path.c_str(),
                twist.vx_mps, twist.vy_mps, twist.omega_radps);
    if (twist.vx_mps != asked.vx_mps || twist.vy_mps != asked.vy_mps ||
        twist.omega_radps != asked.omega_radps) {
      std::printf(" (desaturated: the asked twist needs %.3f m/s at a wheel, limit %.3f)",
                  kinematics.MaxWheelSpeed(asked), robot.limits.wheel_speed_mps);
    }
    std::printf(", %.2f s\n", seconds);

    auto simulator = MakeSimulator(ParseSimKind(sim_name), robot);
    const std::vector<DriveSample> samples =
        DriveTwist(*simulator, kinematics, twist, seconds, kControlDt_s);
    KinematicSimulator reference(robot);
    const std::vector<DriveSample> reference_samples =
        DriveTwist(reference, kinematics, twist, seconds, kControlDt_s);

    std::printf("  %-26s %9s %9s %9s\n", "final pose", "x (m)", "y (m)", "theta");
    PrintPose((sim_name + " simulator").c_str(), samples.back().state.pose);
    PrintPose("kinematic simulator", reference_samples.back().state.pose);
    PrintPose("constant twist (no lag)", Integrate(Pose2{}, twist, samples.back().t_s));
    if (!simulator->Healthy()) {
      std::printf("the simulator became unhealthy at t = %.2f s: %s\n", samples.back().t_s,
                  simulator->UnhealthyReason().c_str());
    }
    if (!csv_path.empty()) {
      WriteFileAtomically(csv_path, TrajectoryCsv(samples));
      std::printf("trajectory: %s (%zu rows)\n", csv_path.c_str(), samples.size());
    }
    return simulator->Healthy() ? 0 : 1;
  });
}

}  // namespace serl
