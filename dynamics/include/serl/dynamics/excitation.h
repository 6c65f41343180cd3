#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "serl/dynamics/simulator.h"
#include "serl/kinematics/motion_log.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// How a calibration log drives the robot: a target held for a few seconds at a time, reached by
// stopping, steering and then driving (AlignBeforeDriving) with gentle accelerations.
enum class Excitation {
  // Random twists, each wheel's contact velocity then disturbed by up to 40% of v_max in a
  // random direction, held 2–4 s, from a seed. The wheels disagree on purpose: motion with
  // consistent wheels shows only 9 of the 16 wheel parameters' combinations (kinematics/README.md
  // K7).
  // A real robot slips while its wheels disagree; use it in simulation or with care.
  kRandom,
  // A fixed cycle of consistent twists (eq. K2): translations in 8 directions, rotations both
  // ways, arcs; each held 3 s. Gentle enough for a real robot.
  kSweep,
  // Consistent twists whose instantaneous centre of rotation moves widely: rotations both ways
  // about the centre, about each wheel and about points 0.5 and 1.5 m ahead, behind and to
  // either side, crabs at 8 angles; each held 3 s. Every wheel's track then turns about many
  // points, which is what (K9) sees the wheel positions in.
  kIcr,
  // Each wheel in turn trails: its drive motor off (it coasts), steered 30° to either side of
  // its contact point's motion, while the other three drive crabs along x and y and a rotation;
  // after each wheel, an arc on all four; each held 3 s. A robot that slips hides a wheel
  // pointing against the others (the body follows the three); a coasting wheel's encoder
  // measures its true direction even while it slides (kinematics/README.md K9). Scrubs the
  // trailing wheel sideways at half its speed.
  kTrail,
};

std::string_view ToString(Excitation excitation);
// False if `name` is not one of the ToString values.
bool Parse(std::string_view name, Excitation* excitation);

// The wheel targets of a log over time.
class ExcitationSchedule {
 public:
  ExcitationSchedule(Excitation excitation, const SwerveKinematics& kinematics, double seconds,
                     std::uint64_t seed);

  // The commands at t, held for dt, for wheels that read `measured`: the target through
  // AlignBeforeDriving, wheel speeds changing by at most 1 m/s² so that no wheel slips.
  WheelCommands Commands(double t_s, double dt_s, const WheelStates& measured) const;

 private:
  struct Segment {
    double end_s;
    std::array<Eigen::Vector2d, kNumWheels> contact_velocity;  // u_i, body frame
    std::array<bool, kNumWheels> coasting{};                   // drive motor off
  };
  RobotParams robot_;
  std::vector<Segment> segments_;
};

// Drives `simulator` from rest at the origin through `schedule` for `seconds` and records a
// row every control period, the first at t = 0: the pose at t, the encoder readings averaged
// over the period ending at t (sampled every physics step, as count-difference encoders
// report them; steering by circular mean) and the commands sent at t (held until the next
// row). `seed` drives the simulator's sensor noise. Throws std::runtime_error if the simulator
// becomes unhealthy.
MotionLog RecordMotionLog(Simulator& simulator, const ExcitationSchedule& schedule, double seconds,
                          double control_dt_s, double physics_dt_s, std::uint64_t seed);

}  // namespace serl
