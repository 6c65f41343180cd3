// The C++ side of the Python module `serl` (apps/python/serl/__init__.py is the Python side,
// which adds the Gymnasium API on top): the environment, policies, the analytic controller and
// the kinematics, with serl's errors as Python exceptions carrying the C++ message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <random>
#include <tuple>

#include "serl/agents/analytic_controller.h"
#include "serl/agents/checkpoint.h"
#include "serl/control/deployed_actor.h"
#include "serl/curriculum/goal_generator.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/analytic_policy.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/controller_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/robot_file.h"
#include "serl/io/sim_kind.h"
#include "serl/io/train_config.h"

namespace py = pybind11;

namespace serl {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A file that cannot be read or parsed (std::runtime_error from ReadFile or ParsePolicyFile) as
// the ConfigError every bad file raises in Python.
template <typename F>
auto FileErrorsAsConfigErrors(F&& load) {
  try {
    return load();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
}

// ValueError naming `what` unless every value is finite.
void RequireFinite(std::initializer_list<double> values, const char* what) {
  for (const double v : values)
    if (!std::isfinite(v)) throw py::value_error(std::string(what) + ": expected finite numbers");
}

RobotParams RobotOrDefault(const std::string& path) {
  return LoadRobotFile(path.empty() ? DataPath("robots/default.yaml") : path);
}

// The observation as the controller computes it (float64: serl.Policy's act on it is then the
// controller's action to the bit).
DoubleArray ToArray(const Eigen::VectorXd& v) {
  DoubleArray out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

// The environment of a training config (over `ours`, or over the shipped preset its own
// `preset:` key names, as `serl train` reads it) on either simulator, the
// robot file believed by the controller (default data/robots/default.yaml). Goals without an
// explicit one are the config's uniform, Difficulty-Manager-free goals.
class Env {
 public:
  Env(const std::string& sim, const std::string& robot, const std::string& config_path,
      const std::string& policy_path)
      : policy_(PolicyOrNone(policy_path)),
        config_(policy_ ? PolicyTrainConfig(*policy_, policy_path)
                        : LoadPresetWithConfig("ours", false, config_path)),
        robot_(robot.empty() && policy_ ? LoadRobotFile(ResolveDataPath(config_.robot))
                                        : RobotOrDefault(robot)),
        env_(MakeEnvironment(
            config_, robot_, ParseSimKind(sim),
            ConfigPolicy(config_, policy_ ? std::optional(policy_->actor) : std::nullopt))),
        uniform_goals_(UniformGoals(config_)),
        rng_(std::random_device{}()) {
    if (policy_ && !config_path.empty())
      throw ConfigError(
          "config: give a policy (its training config decides) or a config, not both");
    if (policy_) CheckActorFits(policy_->actor, env_, policy_path);
  }

  py::tuple Reset(std::optional<std::uint64_t> seed,
                  std::optional<std::tuple<double, double, double>> goal) {
    if (seed) rng_.seed(*seed);
    Pose2 X_WG;
    if (goal) {
      X_WG = {std::get<0>(*goal), std::get<1>(*goal), std::get<2>(*goal)};
      if (const std::string problem = GoalProblem(X_WG); !problem.empty())
        throw py::value_error("goal: " + problem);
    } else {
      X_WG = uniform_goals_.TrainingGoal(0, rng_);
    }
    const std::uint64_t episode_seed = rng_();
    const DoubleArray obs = ToArray(env_.Reset(X_WG, episode_seed));
    py::dict info;
    info["goal"] = py::make_tuple(X_WG.x_m, X_WG.y_m, X_WG.theta_rad);
    return py::make_tuple(obs, info);
  }

  py::tuple Step(const DoubleArray& action) {
    if (action.ndim() != 1 || action.shape(0) != kActionSize)
      throw py::value_error("action: expected shape (12,), got " + Shape(action));
    Action a;
    for (int k = 0; k < kActionSize; ++k) {
      a[k] = action.data()[k];
      if (!std::isfinite(a[k]))
        throw py::value_error("action[" + std::to_string(k) + "]: expected a finite number");
    }
    const StepResult& r = env_.Step(a);
    py::dict info;
    info["distance_m"] = r.distance_m;
    info["angle_rad"] = r.angle_rad;
    info["truncation"] = std::string(ToString(r.truncation));
    info["truncation_reason"] = r.truncation_reason;
    // What the motors were told after the action's decoding (rigid wheels, steering average,
    // deadband, residual base): per wheel (steer rad, spin rad/s), the robot's own wheel order.
    py::list wheels;
    for (const WheelCommand& c : env_.applied_commands())
      wheels.append(py::make_tuple(c.steer_rad, c.spin_rate_radps));
    info["wheel_commands"] = wheels;
    // What the controller read to compute them (serl.Controller.update's arguments).
    const Measurement& m = env_.commanded_from();
    py::list readings;
    for (const WheelState& w : m.wheels)
      readings.append(py::make_tuple(w.steer_rad, w.spin_rate_radps));
    py::dict measurement;
    measurement["time_s"] = m.time_s;
    measurement["pose"] = py::make_tuple(m.pose.x_m, m.pose.y_m, m.pose.theta_rad);
    measurement["wheels"] = readings;
    info["measurement"] = measurement;
    return py::make_tuple(ToArray(env_.Observation()), r.reward, r.terminated, r.truncated, info);
  }

  int observation_size() const { return env_.ObservationSize(); }
  double observation_clip() const { return env_.config().observation_clip; }
  int max_steps() const { return env_.config().max_steps; }
  std::tuple<double, double, double> true_pose() const {
    const Pose2 p = env_.simulator().TruePose();
    return {p.x_m, p.y_m, p.theta_rad};
  }
  const PoseRegulationEnv& env() const { return env_; }
  // The action of the policy the environment was made with (ValueError without one).
  DoubleArray PolicyAction() const {
    if (!policy_) throw py::value_error("policy_action: the environment was made without a policy");
    Action a;
    env_.ControllerAction(&a);
    DoubleArray out(kActionSize);
    std::copy(a.begin(), a.end(), out.mutable_data());
    return out;
  }

  static std::string Shape(const DoubleArray& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

 private:
  static std::optional<Policy> PolicyOrNone(const std::string& path) {
    if (path.empty()) return std::nullopt;
    return FileErrorsAsConfigErrors([&] { return ParsePolicyFile(ReadFile(path), path); });
  }
  static GoalGenerator UniformGoals(const TrainConfig& config) {
    GoalGeneratorConfig uniform = config.goals;
    uniform.difficulty_manager = false;
    return GoalGenerator(uniform);
  }
  std::optional<Policy> policy_;
  TrainConfig config_;
  RobotParams robot_;
  PoseRegulationEnv env_;
  GoalGenerator uniform_goals_;  // the config's goals without the Difficulty Manager
  std::mt19937_64 rng_;
};

// A policy file's actor: act(obs) for one observation (obs,) or a batch (N, obs).
class PolicyActor {
 public:
  explicit PolicyActor(const std::string& path)
      : policy_(FileErrorsAsConfigErrors([&] { return ParsePolicyFile(ReadFile(path), path); })),
        actor_(policy_.actor) {}

  // In double, as the controller evaluates the actor.
  DoubleArray Act(const DoubleArray& obs) {
    const int n_in = actor_.inputs(), n_out = actor_.outputs();
    const bool single = obs.ndim() == 1;
    if (!(single || obs.ndim() == 2) || obs.shape(obs.ndim() - 1) != n_in)
      throw py::value_error("observation: expected shape (" + std::to_string(n_in) + ",) or (N, " +
                            std::to_string(n_in) + ")");
    const py::ssize_t rows = single ? 1 : obs.shape(0);
    const Eigen::Map<const Eigen::MatrixXd> x(obs.data(), n_in, rows);
    if (!x.allFinite()) throw py::value_error("observation: expected finite numbers");
    DoubleArray out = single ? DoubleArray(n_out) : DoubleArray({rows, py::ssize_t{n_out}});
    for (py::ssize_t r = 0; r < rows; ++r)
      actor_.Act(x.data() + r * n_in, out.mutable_data() + r * n_out);
    return out;
  }
  int observation_size() const { return actor_.inputs(); }
  const std::string& provenance() const { return policy_.provenance; }

 private:
  Policy policy_;
  DeployedActor actor_;
};

class Analytic {
 public:
  Analytic(const std::string& robot, const std::string& gains)
      : controller_(RobotOrDefault(robot),
                    LoadGainsFile(gains.empty() ? DataPath("controllers/analytic.yaml") : gains)) {}

  // The action that makes `env` send the controller's commands (from the measured state), in
  // double: float32 would move the commands it decodes to.
  DoubleArray Act(const Env& env) const {
    const PoseRegulationEnv& e = env.env();
    const SimState& sensed = e.sensed_state();
    const Action a = AnalyticAction(controller_, e.config(), sensed.pose, e.goal(), sensed.wheels);
    DoubleArray out(kActionSize);
    for (int k = 0; k < kActionSize; ++k) out.mutable_data()[k] = a[k];
    return out;
  }

 private:
  AnalyticController controller_;
};

// The robot-side controller (serl::Controller) from a policy file or a gains file and a robot
// file: reset(goal), then update(time_s, pose, wheels) each period.
class PyController {
 public:
  PyController(const std::string& policy, const std::string& gains, const std::string& robot)
      : controller_(FileErrorsAsConfigErrors([&] { return Load(policy, gains, robot); })) {
    controller_.Activate();
  }

  void Reset(std::tuple<double, double, double> goal) {
    const Pose2 X_WG{std::get<0>(goal), std::get<1>(goal), std::get<2>(goal)};
    if (const std::string problem = GoalProblem(X_WG); !problem.empty())
      throw py::value_error("goal: " + problem);
    controller_.Reset(X_WG);
  }

  std::vector<std::tuple<double, double>> Update(
      double time_s, std::tuple<double, double, double> pose,
      const std::vector<std::tuple<double, double>>& wheels) {
    if (wheels.size() != kNumWheels)
      throw py::value_error("wheels: expected 4 (steer rad, spin rad/s) readings, fl, fr, rl, rr");
    Measurement m{time_s, {std::get<0>(pose), std::get<1>(pose), std::get<2>(pose)}, {}};
    for (std::size_t i = 0; i < kNumWheels; ++i)
      m.wheels[i] = {std::get<0>(wheels[i]), std::get<1>(wheels[i])};
    WheelCommands commands;
    driving_ = controller_.Update(m, &commands);
    std::vector<std::tuple<double, double>> out;
    for (const WheelCommand& c : commands) out.emplace_back(c.steer_rad, c.spin_rate_radps);
    return out;
  }
  bool driving() const { return driving_; }
  std::string stop_reason() const { return std::string(ToString(controller_.stop_reason())); }
  void Activate() { controller_.Activate(); }
  void Deactivate() { controller_.Deactivate(); }

 private:
  static Controller Load(const std::string& policy, const std::string& gains,
                         const std::string& robot) {
    if (!policy.empty() && !gains.empty())
      throw ConfigError("Controller: give a policy or gains, not both");
    if (!policy.empty()) {
      Policy p = ParsePolicyFile(ReadFile(policy), policy);
      const RobotParams believed = LoadRobotFile(
          robot.empty() ? ResolveDataPath(ReadPolicyControllerSpec(p, policy).robot) : robot);
      return PolicyController(std::move(p), policy, believed);
    }
    return LoadAnalyticController(gains.empty() ? DataPath("controllers/analytic.yaml") : gains,
                                  robot.empty() ? DataPath("robots/default.yaml") : robot);
  }
  Controller controller_;
  bool driving_{false};
};

}  // namespace
}  // namespace serl

PYBIND11_MODULE(_serl, m) {
  using namespace serl;
  m.doc() = "serl: pose regulation of a 4WS4WD robot (C++ core)";
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::class_<Env>(m, "Env")
      .def(py::init<const std::string&, const std::string&, const std::string&,
                    const std::string&>(),
           py::arg("sim"), py::arg("robot"), py::arg("config"), py::arg("policy"))
      .def("policy_action", &Env::PolicyAction)
      .def("reset", &Env::Reset, py::arg("seed") = py::none(), py::arg("goal") = py::none())
      .def("step", &Env::Step, py::arg("action"))
      .def_property_readonly("observation_size", &Env::observation_size)
      .def_property_readonly("observation_clip", &Env::observation_clip)
      .def_property_readonly("max_steps", &Env::max_steps)
      .def_property_readonly("true_pose", &Env::true_pose);
  py::class_<PolicyActor>(m, "Policy")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("act", &PolicyActor::Act, py::arg("observation"))
      .def_property_readonly("observation_size", &PolicyActor::observation_size)
      .def_property_readonly("provenance", &PolicyActor::provenance);
  py::class_<PyController>(m, "Controller")
      .def(py::init<const std::string&, const std::string&, const std::string&>(),
           py::arg("policy"), py::arg("gains"), py::arg("robot"))
      .def("reset", &PyController::Reset, py::arg("goal"))
      .def("update", &PyController::Update, py::arg("time_s"), py::arg("pose"), py::arg("wheels"))
      .def("activate", &PyController::Activate)
      .def("deactivate", &PyController::Deactivate)
      .def_property_readonly("driving", &PyController::driving)
      .def_property_readonly("stop_reason", &PyController::stop_reason);
  py::class_<Analytic>(m, "AnalyticController")
      .def(py::init<const std::string&, const std::string&>(), py::arg("robot") = "",
           py::arg("gains") = "")
      .def("act", &Analytic::Act, py::arg("env"));
  m.def(
      "to_wheel_commands",
      [](std::tuple<double, double, double> twist, const std::string& robot) {
        RequireFinite({std::get<0>(twist), std::get<1>(twist), std::get<2>(twist)}, "twist");
        const SwerveKinematics k(RobotOrDefault(robot));
        const WheelCommands c = k.ToWheelCommands(
            {std::get<0>(twist), std::get<1>(twist), std::get<2>(twist)}, {0.0, 0.0, 0.0, 0.0});
        std::vector<std::tuple<double, double>> out;
        for (const WheelCommand& w : c) out.emplace_back(w.steer_rad, w.spin_rate_radps);
        return out;
      },
      py::arg("twist"), py::arg("robot") = "",
      "eq. (K2): per wheel (steer rad, spin rad/s) for a body twist (vx m/s, vy m/s, omega rad/s)");
  m.def(
      "to_body_twist",
      [](const std::vector<std::tuple<double, double>>& wheels, const std::string& robot) {
        if (wheels.size() != kNumWheels)
          throw py::value_error("wheels: expected 4 (steer rad, spin rad/s) pairs");
        const SwerveKinematics k(RobotOrDefault(robot));
        WheelStates states;
        for (std::size_t i = 0; i < kNumWheels; ++i) {
          states[i] = {std::get<0>(wheels[i]), std::get<1>(wheels[i])};
          RequireFinite({states[i].steer_rad, states[i].spin_rate_radps}, "wheels");
        }
        const Twist2 t = k.ToBodyTwist(states).twist;
        return std::make_tuple(t.vx_mps, t.vy_mps, t.omega_radps);
      },
      py::arg("wheels"), py::arg("robot") = "",
      "eq. (K3): the least-squares body twist (vx, vy, omega) of four wheels' (steer, spin)");
}
