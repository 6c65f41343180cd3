// Wall time of serl's calibration (eqs. K7, K9) on logs of a given length, one line per case:
//   calibrate log=ode-sweep seconds=120 residual=both mode=local fit_s=N windows=M ...
// Logs: the ODE robot with a smaller front-left wheel and a turned front-right encoder, driven
// by the sweep and by the trail excitation (fitted from its coasting wheels); and the kinematic
// simulator of a perturbed robot driven by the random excitation.
#include <chrono>
#include <cstdio>
#include <string>

#include "bench_args.h"
#include "serl/agents/float_environment.h"
#include "serl/dynamics/excitation.h"
#include "serl/dynamics/simulator_factory.h"
#include "serl/kinematics/calibration.h"

namespace serl {
namespace {

using Clock = std::chrono::steady_clock;

MotionLog Record(SimKind kind, const PlantOptions& plant, Excitation excitation, double seconds) {
  const RobotParams robot;
  const std::unique_ptr<Simulator> simulator = MakeSimulator(kind, robot, plant);
  const SwerveKinematics kinematics(robot);
  MotionLog log = RecordMotionLog(
      *simulator, ExcitationSchedule(excitation, kinematics, seconds, 1), seconds, 0.05, 0.005, 1);
  log.source = "bench";
  return log;
}

void Time(const char* name, const MotionLog& log, double seconds, CalibrationResidual residual,
          bool global) {
  CalibrationOptions options;
  options.residual = residual;
  options.global = global;
  const auto start = Clock::now();
  const CalibrationReport report = Calibrate(RobotParams{}, {log}, options);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf(
      "calibrate log=%s seconds=%.0f residual=%s mode=%s fit_s=%.3f windows=%zu "
      "rms_mm=%.2f->%.2f coasting_rms_mm=%.2f->%.2f\n",
      name, seconds, std::string(ToString(residual)).c_str(), global ? "global" : "local", elapsed,
      report.window_count, 1e3 * report.before.position_m, 1e3 * report.after.position_m,
      1e3 * report.coasting_before_m, 1e3 * report.coasting_after_m);
}

}  // namespace
}  // namespace serl

int main(int argc, char** argv) {
  using namespace serl;
  const BenchArgs args(argc, argv, "usage: calibration_bench [log seconds (120)]");
  const double seconds = args.Number(1, "log seconds", 120.0, 10.0, 36000.0);
  FlushSubnormalsOnThisThread();
  PlantOptions mismatch;
  mismatch.radius_scale[0] = 0.95;
  mismatch.steer_offset_rad[1] = 0.0524;
  mismatch.pose_noise_m = 0.001;
  mismatch.pose_noise_rad = 0.001;
  const MotionLog ode = Record(SimKind::kOde, mismatch, Excitation::kSweep, seconds);
  const MotionLog trail = Record(SimKind::kOde, mismatch, Excitation::kTrail, seconds);
  const MotionLog kinematic = Record(SimKind::kKinematic, mismatch, Excitation::kRandom, seconds);
  Time("ode-trail", trail, seconds, CalibrationResidual::kCoast, false);
  for (CalibrationResidual residual :
       {CalibrationResidual::kBody, CalibrationResidual::kWheel, CalibrationResidual::kBoth}) {
    Time("ode-sweep", ode, seconds, residual, false);
    Time("kinematic-random", kinematic, seconds, residual, false);
  }
  for (const CalibrationResidual residual : {CalibrationResidual::kBoth}) {
    Time("ode-sweep", ode, seconds, residual, true);
    Time("kinematic-random", kinematic, seconds, residual, true);
  }
  return 0;
}
