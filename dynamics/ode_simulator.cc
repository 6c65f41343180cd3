#include "serl/dynamics/ode_simulator.h"

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "serl/base/sanitizers.h"
#include "serl/base/validate.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

// An internal error or failed assertion inside ODE. ODE's default handlers abort the process;
// ours throw this instead (libode is C++ with unwind tables), and Advance turns it into an
// unhealthy simulator whose reason is ODE's message.
class OdeFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string FormatOdeMessage(int number, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  return "ODE error " + std::to_string(number) + ": " + text;
}

[[noreturn]] void ThrowOdeFault(int number, const char* format, va_list args) {
  throw OdeFault(FormatOdeMessage(number, format, args));
}

// ODE's warnings (e.g. "LCP internal error, s <= 0 (s=...)") do not stop it: each kind (its
// format) is shown once, not once per physics step.
void WarnOnce(int number, const char* format, va_list args) {
  static std::mutex mutex;
  static std::set<std::string> shown;
  const std::string text = FormatOdeMessage(number, format, args);
  std::lock_guard<std::mutex> lock(mutex);
  if (shown.insert(format).second)
    std::fprintf(stderr, "serl: warning from ODE (shown once; more like it follow silently): %s\n",
                 text.c_str());
}

// ODE keeps library-wide state: dInitODE2 may be called once until dCloseODE. This counts the
// simulators alive in the process so that several can coexist; with the handlers above, it is
// the only static state in serl, and it mirrors what ODE itself holds.
class OdeLibraryUse {
 public:
  OdeLibraryUse() {
    std::lock_guard<std::mutex> lock(Mutex());
    if (Count()++ == 0) {
      dInitODE2(0);
      dSetErrorHandler(&ThrowOdeFault);
      dSetDebugHandler(&ThrowOdeFault);
      dSetMessageHandler(&WarnOnce);
    }
    dAllocateODEDataForThread(dAllocateMaskAll);
  }
  ~OdeLibraryUse() {
    std::lock_guard<std::mutex> lock(Mutex());
    if (--Count() == 0) dCloseODE();
  }
  OdeLibraryUse(const OdeLibraryUse&) = delete;
  OdeLibraryUse& operator=(const OdeLibraryUse&) = delete;

 private:
  static std::mutex& Mutex() {
    static std::mutex mutex;
    return mutex;
  }
  static int& Count() {
    static int count = 0;
    return count;
  }
};

// Spring-damper (stiffness kp, damping kd) as ODE's ERP and CFM for a step dt.
struct ErpCfm {
  double erp;
  double cfm;
};
ErpCfm SpringDamper(double dt, double kp, double kd) {
  return {dt * kp / (dt * kp + kd), 1.0 / (dt * kp + kd)};
}

Eigen::Vector3d ToEigen(const dReal* v) { return {v[0], v[1], v[2]}; }

// Rotation matrix of a body as Eigen (ODE stores 3×4, row-major, 4th column padding).
Eigen::Matrix3d Rotation(dBodyID body) {
  const dReal* R = dBodyGetRotation(body);
  Eigen::Matrix3d out;
  out << R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10];
  return out;
}

}  // namespace

bool OdeConfig::Validate(std::string* error) const {
  return CheckInRange(error, "physics_dt_s", physics_dt_s, 1e-4, 0.05) &&
         CheckNonNegative(error, "gravity_mps2", gravity_mps2) &&
         CheckPositive(error, "friction", friction) &&
         CheckPositive(error, "contact_stiffness_npm", contact_stiffness_npm) &&
         CheckPositive(error, "contact_damping_nspm", contact_damping_nspm) &&
         CheckPositive(error, "suspension_stiffness_npm", suspension_stiffness_npm) &&
         CheckPositive(error, "suspension_damping_nspm", suspension_damping_nspm) &&
         CheckInRange(error, "steer_gain_per_s", steer_gain_per_s, 1e-3, 1.0 / physics_dt_s) &&
         CheckPositive(error, "max_speed_mps", max_speed_mps) &&
         CheckInRange(error, "max_tilt_rad", max_tilt_rad, 0.0, kPi);
}

// ODE's default stepping threading implementation is one global object: two worlds stepped
// at once from two threads crash in it (seen: "assertion failed in WaitWakeup()" when the test
// protocol ran two models in parallel). Each simulator therefore owns a self-threaded one.
struct OdeSimulator::Context {
  OdeLibraryUse library;
  dThreadingImplementationID threading = dThreadingAllocateSelfThreadedImplementation();
  ~Context() { dThreadingFreeImplementation(threading); }
};

// Every ODE handle of one robot world. Signs of hinge2 (docs/ode.md) are confined to
// SetSteerRate/SetSpinRate/PhysicalSteer/SpinRate below.
struct OdeSimulator::World {
  dWorldID world = nullptr;
  dJointGroupID contacts = nullptr;
  dGeomID ground = nullptr;
  dBodyID chassis = nullptr;
  dGeomID chassis_geom = nullptr;
  std::array<dBodyID, kNumWheels> wheels{};
  std::array<dGeomID, kNumWheels> wheel_geoms{};
  std::array<dJointID, kNumWheels> hinges{};

  World(const RobotParams& robot, const PlantOptions& options, const OdeConfig& config,
        const Pose2& start, dThreadingImplementationID threading);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Spin axis (hinge2 axis 2) in the world.
  Eigen::Vector3d SpinAxis(std::size_t i) const {
    dVector3 axis;
    dJointGetHinge2Axis2(hinges[i], axis);
    return ToEigen(axis);
  }
  // Physical steering angle: the spin axis seen from the chassis, β + δ = atan2(−a_x, a_y).
  // R_WC is the chassis rotation, read once per step by the caller.
  double PhysicalSteer(std::size_t i, const Eigen::Matrix3d& R_WC) const {
    const Eigen::Vector3d a = R_WC.transpose() * SpinAxis(i);
    return std::atan2(-a.x(), a.y());
  }
  // Wheel spin relative to the chassis about the spin axis; positive rolls forward.
  double SpinRate(std::size_t i) const {
    const Eigen::Vector3d w =
        ToEigen(dBodyGetAngularVel(wheels[i])) - ToEigen(dBodyGetAngularVel(chassis));
    return w.dot(SpinAxis(i));
  }
  // hinge2's motor velocities describe the chassis relative to the wheel: both signs flip.
  void SetSteerRate(std::size_t i, double rate_radps) {
    dJointSetHinge2Param(hinges[i], dParamVel, -rate_radps);
  }
  void SetSpinRate(std::size_t i, double rate_radps) {
    dJointSetHinge2Param(hinges[i], dParamVel2, -rate_radps);
  }
  // 0 switches the drive motor off: the wheel coasts.
  void SetDriveTorqueLimit(std::size_t i, double torque_nm) {
    dJointSetHinge2Param(hinges[i], dParamFMax2, torque_nm);
  }
};

OdeSimulator::World::World(const RobotParams& robot, const PlantOptions& options,
                           const OdeConfig& config, const Pose2& start,
                           dThreadingImplementationID threading) {
  world = dWorldCreate();
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                       threading);
  dWorldSetGravity(world, 0.0, 0.0, -config.gravity_mps2);
  dWorldSetAutoDisableFlag(world, 0);
  contacts = dJointGroupCreate(0);
  ground = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);

  double axle_height = 0.0;
  for (const WheelGeometry& w : robot.wheels) axle_height = std::max(axle_height, w.radius_m);

  // The chassis sits on the axles: its CoM is half its height above them.
  const double c = std::cos(start.theta_rad);
  const double s = std::sin(start.theta_rad);
  dMatrix3 yaw;
  dRFromAxisAndAngle(yaw, 0.0, 0.0, 1.0, start.theta_rad);
  chassis = dBodyCreate(world);
  dMass mass;
  dMassSetBoxTotal(&mass, robot.chassis.mass_kg, robot.chassis.length_m, robot.chassis.width_m,
                   robot.chassis.height_m);
  dBodySetMass(chassis, &mass);
  dBodySetPosition(chassis, start.x_m, start.y_m, axle_height + robot.chassis.height_m / 2.0);
  dBodySetRotation(chassis, yaw);
  chassis_geom =
      dCreateBox(nullptr, robot.chassis.length_m, robot.chassis.width_m, robot.chassis.height_m);
  dGeomSetBody(chassis_geom, chassis);

  // ODE cylinders lie along their local z; turning the body −90° about x puts z on the spin
  // axis (body y of a straight wheel).
  dMatrix3 wheel_tilt, wheel_rotation;
  dRFromAxisAndAngle(wheel_tilt, 1.0, 0.0, 0.0, -kPi / 2.0);
  dMultiply0(wheel_rotation, yaw, wheel_tilt, 3, 3, 3);
  const ErpCfm suspension = SpringDamper(config.physics_dt_s, config.suspension_stiffness_npm,
                                         config.suspension_damping_nspm);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelGeometry& g = robot.wheels[i];
    const double wx = start.x_m + c * g.position_m.x() - s * g.position_m.y();
    const double wy = start.y_m + s * g.position_m.x() + c * g.position_m.y();
    wheels[i] = dBodyCreate(world);
    dMassSetCylinderTotal(&mass, robot.wheel_body.mass_kg, 3, g.radius_m, robot.wheel_body.width_m);
    dBodySetMass(wheels[i], &mass);
    dBodySetPosition(wheels[i], wx, wy, g.radius_m);
    dBodySetRotation(wheels[i], wheel_rotation);
    // Spheres track the kinematics within 0.2%; wide cylinders scrub when turning in place.
    wheel_geoms[i] = dCreateSphere(nullptr, g.radius_m);
    dGeomSetBody(wheel_geoms[i], wheels[i]);

    // The chassis must be body 1: axis 1 (steering) belongs to it.
    hinges[i] = dJointCreateHinge2(world, nullptr);
    dJointAttach(hinges[i], chassis, wheels[i]);
    dJointSetHinge2Anchor(hinges[i], wx, wy, g.radius_m);
    const dReal steer_axis[3] = {0.0, 0.0, 1.0};
    // Wheels start physically straight whatever their offset.
    const dReal spin_axis[3] = {-s, c, 0.0};
    dJointSetHinge2Axes(hinges[i], steer_axis, spin_axis);
    dJointSetHinge2Param(hinges[i], dParamSuspensionERP, suspension.erp);
    dJointSetHinge2Param(hinges[i], dParamSuspensionCFM, suspension.cfm);
    // Motors are off until their force limits are set.
    dJointSetHinge2Param(hinges[i], dParamFMax, robot.limits.steer_torque_nm);
    SetDriveTorqueLimit(i, robot.limits.drive_torque_nm * options.drive_torque_scale[i]);
    dJointSetHinge2Param(hinges[i], dParamVel, 0.0);
    dJointSetHinge2Param(hinges[i], dParamVel2, 0.0);
  }
}

OdeSimulator::World::~World() {
  for (dGeomID geom : wheel_geoms) dGeomDestroy(geom);
  dGeomDestroy(chassis_geom);
  dGeomDestroy(ground);
  dJointGroupDestroy(contacts);
  dWorldDestroy(world);  // also destroys the bodies and joints
}

OdeSimulator::OdeSimulator(const RobotParams& robot_file, const PlantOptions& options,
                           const OdeConfig& config)
    : robot_file_(robot_file),
      true_robot_(TrueRobot(robot_file, options)),
      options_(options),
      config_(config),
      context_(std::make_unique<Context>()),
      noise_(options) {
  Reset(Pose2{}, 0);
}

OdeSimulator::~OdeSimulator() {
  if (faulted_) AbandonFaultedWorld();
}

#ifdef SERL_UNDER_ASAN
// ODE's threading implementation preallocates job records that a step interrupted by an ODE
// error (AbandonFaultedWorld) leaves unreferenced; they are ODE's, and never grow.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:dxtemplateThreadingImplementation\n";
}
#endif

void OdeSimulator::AbandonFaultedWorld() {
  // Kept for the life of the process, never destroyed: destroying them runs ODE's checks on
  // the interrupted step, which fail. Held from a static, so that a leak checker sees them as
  // reachable; a lock, since simulators on several threads may fault at once.
  struct Abandoned {
    std::mutex lock;
    std::vector<std::unique_ptr<World>> worlds;
    std::vector<std::unique_ptr<Context>> contexts;
  };
  static Abandoned* const abandoned = new Abandoned;
  {
    const std::lock_guard<std::mutex> hold(abandoned->lock);
    abandoned->worlds.push_back(std::move(world_));
    abandoned->contexts.push_back(std::move(context_));
  }
  context_ = std::make_unique<Context>();
  faulted_ = false;
}

void OdeSimulator::SetPlant(const PlantOptions& options) {
  true_robot_ = TrueRobot(robot_file_, options);
  options_ = options;
  noise_ = SensorNoise(options);
}

void OdeSimulator::Reset(const Pose2& start, std::uint64_t seed) {
  if (faulted_) AbandonFaultedWorld();
  world_.reset();
  world_ = std::make_unique<World>(true_robot_, options_, config_, start, context_->threading);
  unhealthy_reason_.clear();
  ReadTruth();
  for (std::size_t i = 0; i < kNumWheels; ++i) commands_[i] = {truth_.wheels[i].steer_rad, 0.0};
  noise_.Reset(seed);
  measured_ = noise_.Measure(truth_);
}

void OdeSimulator::Command(const WheelCommands& commands) { commands_ = commands; }

void OdeSimulator::Advance(double dt_s) {
  try {
    for (int k = PhysicsStepsIn(dt_s, config_.physics_dt_s); k > 0 && Healthy(); --k) PhysicsStep();
  } catch (const OdeFault& fault) {
    unhealthy_reason_ = fault.what();  // the episode ends; Reset builds a new world
    faulted_ = true;
  }
  ReadTruth();
  if (Healthy()) CheckHealth();
  measured_ = noise_.Measure(truth_);
}

void OdeSimulator::PhysicsStep() {
  World& w = *world_;
  const double dt = config_.physics_dt_s;
  const double steer_rate_limit = true_robot_.limits.steer_rate_radps;
  const Eigen::Matrix3d R_WC = Rotation(w.chassis);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    // Steering servo: rate = kp · wrap(target − angle), clamped to the rate limit. The target
    // is physical: the encoder's command plus the wheel's true offset.
    const double target = commands_[i].steer_rad + true_robot_.wheels[i].steer_offset_rad;
    w.SetSteerRate(
        i, std::clamp(config_.steer_gain_per_s * WrapAngle(target - w.PhysicalSteer(i, R_WC)),
                      -steer_rate_limit, steer_rate_limit));
    const double spin_limit = robot_file_.limits.wheel_speed_mps / robot_file_.wheels[i].radius_m;
    w.SetSpinRate(i, std::clamp(commands_[i].spin_rate_radps, -spin_limit, spin_limit));
    w.SetDriveTorqueLimit(i, commands_[i].coasting ? 0.0
                                                   : true_robot_.limits.drive_torque_nm *
                                                         options_.drive_torque_scale[i]);
  }

  // Contacts: wheel spheres and chassis box against the ground, soft, with friction direction 1
  // along the wheel's rolling direction (spin axis × normal).
  const ErpCfm soft = SpringDamper(dt, config_.contact_stiffness_npm, config_.contact_damping_nspm);
  const double mu = config_.friction * options_.friction_scale;
  auto add_contacts = [&](dGeomID geom, const Eigen::Vector3d* spin_axis) {
    constexpr int kMaxContacts = 4;
    dContact contact[kMaxContacts];
    const int n = dCollide(geom, w.ground, kMaxContacts, &contact[0].geom, sizeof(dContact));
    for (int k = 0; k < n; ++k) {
      dSurfaceParameters& surface = contact[k].surface;
      // Approx1: mu is a coefficient, not a force cap in newtons (docs/ode.md).
      surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactMu2;
      surface.mu = mu;
      surface.mu2 = mu;
      surface.soft_erp = soft.erp;
      surface.soft_cfm = soft.cfm;
      if (spin_axis != nullptr) {
        const Eigen::Vector3d rolling = spin_axis->cross(ToEigen(contact[k].geom.normal));
        if (rolling.norm() > 1e-6) {
          surface.mode |= dContactFDir1;
          const Eigen::Vector3d dir = rolling.normalized();
          contact[k].fdir1[0] = dir.x();
          contact[k].fdir1[1] = dir.y();
          contact[k].fdir1[2] = dir.z();
        }
      }
      dJointID joint = dJointCreateContact(w.world, w.contacts, &contact[k]);
      dJointAttach(joint, dGeomGetBody(contact[k].geom.g1), dGeomGetBody(contact[k].geom.g2));
    }
  };
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const Eigen::Vector3d axis = w.SpinAxis(i);
    add_contacts(w.wheel_geoms[i], &axis);
  }
  add_contacts(w.chassis_geom, nullptr);

  dWorldStep(w.world, dt);
  dJointGroupEmpty(w.contacts);
}

void OdeSimulator::ReadTruth() {
  const World& w = *world_;
  const dReal* p = dBodyGetPosition(w.chassis);
  const Eigen::Matrix3d R = Rotation(w.chassis);
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  truth_.pose = {p[0], p[1], yaw};
  const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(w.chassis));
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  truth_.twist = {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), dBodyGetAngularVel(w.chassis)[2]};
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    truth_.wheels[i].steer_rad =
        WrapAngle(w.PhysicalSteer(i, R) - true_robot_.wheels[i].steer_offset_rad);
    truth_.wheels[i].spin_rate_radps = w.SpinRate(i);
  }
}

void OdeSimulator::CheckHealth() {
  const World& w = *world_;
  const Eigen::Vector3d position = ToEigen(dBodyGetPosition(w.chassis));
  const Eigen::Vector3d velocity = ToEigen(dBodyGetLinearVel(w.chassis));
  const Eigen::Vector3d spin = ToEigen(dBodyGetAngularVel(w.chassis));
  if (!position.allFinite() || !velocity.allFinite() || !spin.allFinite()) {
    unhealthy_reason_ = "non-finite chassis state";
  } else if (velocity.norm() > config_.max_speed_mps) {
    unhealthy_reason_ =
        "exploded: chassis speed above " + std::to_string(config_.max_speed_mps) + " m/s";
  } else if (std::acos(std::clamp(Rotation(w.chassis)(2, 2), -1.0, 1.0)) > config_.max_tilt_rad) {
    unhealthy_reason_ =
        "toppled: chassis tilt above " + std::to_string(config_.max_tilt_rad) + " rad";
  }
}

}  // namespace serl
