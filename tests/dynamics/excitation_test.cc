#include "serl/dynamics/excitation.h"

#include <Eigen/QR>
#include <catch2/catch.hpp>
#include <cmath>

#include "serl/dynamics/kinematic_simulator.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

WheelStates AtRest() { return WheelStates{}; }

TEST_CASE("Excitations are named as the log command spells them", "[dynamics][excitation]") {
  for (Excitation e :
       {Excitation::kRandom, Excitation::kSweep, Excitation::kIcr, Excitation::kTrail}) {
    Excitation parsed = e == Excitation::kRandom ? Excitation::kSweep : Excitation::kRandom;
    REQUIRE(Parse(ToString(e), &parsed));
    CHECK(parsed == e);
  }
  Excitation untouched = Excitation::kSweep;
  CHECK_FALSE(Parse("chirp", &untouched));
  CHECK(untouched == Excitation::kSweep);
}

TEST_CASE("The sweep and icr keep the wheels consistent, random disagrees, the same for a seed",
          "[dynamics][excitation]") {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  // Wheels that do what they are told (each period's measurement the last command): from
  // rest the sweep steers, then speeds all wheels up by one shared fraction, so its commands
  // always agree on one twist (eq. K3's residual 0); random's disagree once they drive.
  auto worst_residual = [&](Excitation e) {
    const ExcitationSchedule schedule(e, kinematics, 60.0, 1);
    double worst = 0.0;
    for (double t0 : {1.0, 10.0, 25.0, 40.0}) {
      WheelStates measured = AtRest();
      for (int k = 0; k < 40; ++k) {
        const WheelCommands c = schedule.Commands(t0 + 0.05 * k, 0.05, measured);
        for (std::size_t i = 0; i < kNumWheels; ++i)
          measured[i] = {c[i].steer_rad, c[i].spin_rate_radps};
        worst = std::max(worst, kinematics.ToBodyTwist(measured).residual_mps);
      }
    }
    return worst;
  };
  CHECK(worst_residual(Excitation::kSweep) < 1e-9);
  CHECK(worst_residual(Excitation::kIcr) < 1e-9);
  CHECK(worst_residual(Excitation::kRandom) > 0.05);
  // The same seed, the same schedule; another seed, another one.
  const ExcitationSchedule a(Excitation::kRandom, kinematics, 30.0, 1);
  const ExcitationSchedule b(Excitation::kRandom, kinematics, 30.0, 1);
  const ExcitationSchedule c(Excitation::kRandom, kinematics, 30.0, 2);
  CHECK(a.Commands(5.0, 0.05, AtRest())[0].steer_rad ==
        b.Commands(5.0, 0.05, AtRest())[0].steer_rad);
  CHECK(a.Commands(5.0, 0.05, AtRest())[0].steer_rad !=
        c.Commands(5.0, 0.05, AtRest())[0].steer_rad);
}

TEST_CASE("The trail excitation coasts one wheel at a time, 30 degrees off the others' motion",
          "[dynamics][excitation]") {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  const ExcitationSchedule schedule(Excitation::kTrail, kinematics, 120.0, 1);
  std::array<int, kNumWheels> coasting_rows{};
  int left = 0, right = 0;
  WheelStates measured = AtRest();  // wheels that do what they are told
  for (int k = 0; k < 2400; ++k) {
    const WheelStates before = measured;
    const WheelCommands c = schedule.Commands(0.05 * k, 0.05, measured);
    for (std::size_t i = 0; i < kNumWheels; ++i)
      measured[i] = {c[i].steer_rad, c[i].spin_rate_radps};
    // Held: every wheel at its target (not stopping, steering or speeding up).
    bool held = true;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      held =
          held && c[i].spin_rate_radps != 0.0 && c[i].spin_rate_radps == before[i].spin_rate_radps;
    int coasting = -1;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      if (!c[i].coasting) continue;
      CHECK(coasting == -1);  // one at a time
      coasting = static_cast<int>(i);
      ++coasting_rows[i];
    }
    if (coasting < 0 || !held) continue;
    // The twist the three driven wheels agree on (least squares of eq. K1, residual 0) ...
    Eigen::Matrix<double, 6, 3> A;
    Eigen::Matrix<double, 6, 1> u;
    for (std::size_t j = 0, row = 0; j < kNumWheels; ++j) {
      if (static_cast<int>(j) == coasting) continue;
      const Eigen::Vector2d& p = robot.wheels[j].position_m;
      A.block<2, 3>(row, 0) << 1.0, 0.0, -p.y(), 0.0, 1.0, p.x();
      u.segment<2>(row) = robot.wheels[j].radius_m * c[j].spin_rate_radps *
                          Eigen::Vector2d(std::cos(c[j].steer_rad), std::sin(c[j].steer_rad));
      row += 2;
    }
    const Eigen::Vector3d t = A.colPivHouseholderQr().solve(u);
    REQUIRE((A * t - u).norm() < 1e-9);
    // ... moves the coasting wheel's contact point 30° off its steering (either way round).
    const Eigen::Vector2d v =
        kinematics.ContactVelocity({t.x(), t.y(), t.z()}, static_cast<std::size_t>(coasting));
    const double off = WrapAngle(c[coasting].steer_rad - std::atan2(v.y(), v.x()));
    const double folded = std::abs(off) > kPi / 2 ? WrapAngle(off + kPi) : off;
    CHECK(std::abs(folded) == Approx(kPi / 6).margin(1e-6));
    (folded > 0 ? left : right) += 1;
  }
  for (int rows : coasting_rows) CHECK(rows > 300);  // each wheel ~20% of the time
  CHECK(left > 300);
  CHECK(right > 300);
}

TEST_CASE("Excitation changes no wheel's speed by more than 1 m/s² and logs every period",
          "[dynamics][excitation]") {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  KinematicSimulator sim(robot);
  const double dt = 0.05;
  const MotionLog log = RecordMotionLog(
      sim, ExcitationSchedule(Excitation::kSweep, kinematics, 20.0, 1), 20.0, dt, 0.005, 1);
  REQUIRE(log.samples.size() == 401);
  CHECK(log.samples[0].t_s == 0.0);
  CHECK(log.samples[0].pose.x_m == 0.0);
  double fastest = 0.0;
  for (const MotionSample& s : log.samples) {
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const double change_mps =
          std::abs(s.commanded[i].spin_rate_radps - s.measured[i].spin_rate_radps) *
          robot.wheels[i].radius_m;
      CHECK(change_mps <= 1.0 * dt + 1e-12);
      fastest =
          std::max(fastest, std::abs(s.measured[i].spin_rate_radps) * robot.wheels[i].radius_m);
    }
  }
  CHECK(fastest > 0.5 * robot.limits.wheel_speed_mps);  // it does drive
}

TEST_CASE("icr turns the robot about its centre, each wheel and points around it",
          "[dynamics][excitation]") {
  // Drive the kinematic simulator through the whole cycle and collect each hold's centre of
  // rotation c = (−v_y, v_x)/ω from the measured motion.
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  KinematicSimulator sim(robot, PlantOptions{});
  // 13 centres (the robot's, 4 wheels, 8 points around) × 2 directions + 8 crabs, 3 s each.
  const double seconds = 3.0 * 34;
  const MotionLog log = RecordMotionLog(
      sim, ExcitationSchedule(Excitation::kIcr, kinematics, seconds, 1), seconds, 0.05, 0.005, 1);
  std::vector<Eigen::Vector2d> centres;
  int crabs = 0;
  for (double t = 2.5; t < seconds; t += 3.0) {
    const std::size_t k = static_cast<std::size_t>(std::lround(t / 0.05));
    const Twist2 twist = kinematics.ToBodyTwist(log.samples[k].measured).twist;
    if (std::abs(twist.omega_radps) < 1e-6) {
      ++crabs;
      continue;
    }
    centres.emplace_back(-twist.vy_mps / twist.omega_radps, twist.vx_mps / twist.omega_radps);
  }
  CHECK(crabs == 8);
  REQUIRE(centres.size() == 26);
  auto visited = [&](const Eigen::Vector2d& c) {
    return std::count_if(centres.begin(), centres.end(), [&](const Eigen::Vector2d& seen) {
             return (seen - c).norm() < 1e-3;
           }) == 2;  // both ways
  };
  CHECK(visited({0.0, 0.0}));
  for (const WheelGeometry& g : robot.wheels) CHECK(visited(g.position_m));
  for (double d : {0.5, 1.5}) {
    CHECK(visited({d, 0.0}));
    CHECK(visited({-d, 0.0}));
    CHECK(visited({0.0, d}));
    CHECK(visited({0.0, -d}));
  }
}

}  // namespace

}  // namespace serl
