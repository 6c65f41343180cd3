"""serl: pose regulation of a four-wheel-steering, four-wheel-driving robot.

The environment speaks Gymnasium's API (a real ``gymnasium.spaces.Box`` and ``gymnasium.Env``
where gymnasium is importable); policies, the analytic controller and the kinematics come from
serl's C++ core (``serl._serl``). Errors carry serl's messages: bad files raise
``serl.ConfigError`` (a ``ValueError``), bad actions ``ValueError``.
"""

import numpy as np

from . import _serl
from ._serl import ConfigError, to_body_twist, to_wheel_commands

try:  # Gymnasium's own types where it is installed
    import gymnasium as _gymnasium

    _Base = _gymnasium.Env
    _Box = _gymnasium.spaces.Box
except ImportError:  # pragma: no cover - depends on the machine
    _gymnasium = None
    _Base = object

    class _Box:
        """The part of gymnasium.spaces.Box serl's spaces need: bounds, shape, dtype."""

        def __init__(self, low, high, shape, dtype=np.float32):
            self.dtype = np.dtype(dtype)
            self.shape = tuple(shape)
            self.low = np.full(self.shape, low, dtype=self.dtype)
            self.high = np.full(self.shape, high, dtype=self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

        def sample(self):
            return np.random.uniform(self.low, self.high).astype(self.dtype)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


ACTION_SIZE = 12


class PoseRegulationEnv(_Base):
    """The pose-regulation task: from (0, 0, 0) to a goal pose, 8 motors driven by 12 values.

    sim: "ode" or "kinematic"; robot: a robot file (default data/robots/default.yaml);
    config: a training config file over the ``ours`` preset, or over the shipped preset its own
    ``preset:`` key names, as ``serl train`` reads it (its ``env``, ``plant``, ``residual``
    sections decide the environment). ``reset(seed=s)`` seeds the goals and the
    episode (the same seed and actions give the same trajectory); ``options={"goal": (x, y,
    theta)}`` fixes the goal, otherwise it is drawn uniformly (no Difficulty Manager).
    policy: a policy file instead of a config: the environment it was trained in, as
    ``serl eval`` sets it up (robot default: the policy's); ``policy_action()`` is then its
    action for the current observation. ``step``'s info holds ``wheel_commands`` and the
    ``measurement`` {"time_s", "pose", "wheels"} the controller computed them from.
    """

    metadata = {"render_modes": []}

    def __init__(self, sim="ode", robot=None, config=None, policy=None):
        self._env = _serl.Env(sim, robot or "", config or "", str(policy or ""))
        clip = self._env.observation_clip
        self.observation_space = _Box(-clip, clip, (self._env.observation_size,), np.float64)
        self.action_space = _Box(-1.0, 1.0, (ACTION_SIZE,), np.float32)
        self.max_episode_steps = self._env.max_steps

    def reset(self, seed=None, options=None):
        goal = None
        if options is not None and not isinstance(options, dict):
            raise ValueError(f"options: expected a dict, got {type(options).__name__}")
        unknown = sorted(set(options or {}) - {"goal"})
        if unknown:
            raise ValueError(f"options: unknown key(s) {unknown}; the only option is 'goal'")
        if options is not None and "goal" in options:
            goal = tuple(float(v) for v in options["goal"])
            if len(goal) != 3:
                raise ValueError("options['goal']: expected (x, y, theta)")
        return self._env.reset(seed=seed, goal=goal)

    def step(self, action):
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (ACTION_SIZE,):
            raise ValueError(f"action: expected shape ({ACTION_SIZE},), got {action.shape}")
        return self._env.step(action)

    def policy_action(self):
        """The action of the policy the environment was made with."""
        return self._env.policy_action()

    @property
    def true_pose(self):
        """The simulated robot's true pose (x, y, theta) (observations use the measured one)."""
        return self._env.true_pose


class Controller:
    """The controller a robot runs (serl::Controller): the whole chain serl evaluates.

    Built from a policy file serl wrote (residual ones included; ``robot`` defaults to the
    robot file it was trained with) or from a gains file of the analytic law (``gains``).
    ``reset(goal)`` with goal = (x, y, theta), then each period
    ``update(time_s, pose, wheels) -> [(steer_rad, spin_radps)] * 4``, pose = (x, y, theta) as
    the pose sensor reads it, wheels = four (steer_rad, spin_radps) encoder readings (fl, fr,
    rl, rr). After a stop (``driving`` False) ``stop_reason`` says why: goal_reached,
    non_finite_reading, not_newer, stale, policy_fault, inactive.
    """

    def __init__(self, policy=None, robot=None, gains=None):
        self._controller = _serl.Controller(str(policy or ""), str(gains or ""), str(robot or ""))

    def reset(self, goal):
        self._controller.reset(tuple(float(v) for v in goal))

    def update(self, time_s, pose, wheels):
        return self._controller.update(float(time_s), tuple(float(v) for v in pose),
                                       [tuple(float(v) for v in w) for w in wheels])

    def activate(self):
        self._controller.activate()

    def deactivate(self):
        self._controller.deactivate()

    @property
    def driving(self):
        return self._controller.driving

    @property
    def stop_reason(self):
        return self._controller.stop_reason


class Policy:
    """A policy file's actor: act(obs) for one observation (obs,) or a batch (N, obs)."""

    def __init__(self, path):
        self._policy = _serl.Policy(str(path))

    def act(self, observation):
        return self._policy.act(np.asarray(observation, dtype=np.float64))

    @property
    def provenance(self):
        return self._policy.provenance


class AnalyticController:
    """The tuned analytic controller (eq. A1); gains default to data/controllers/analytic.yaml.

    act(env) returns the action that makes ``env`` send the controller's commands.
    """

    def __init__(self, robot=None, gains=None):
        self._controller = _serl.AnalyticController(robot or "", gains or "")

    def act(self, env):
        return self._controller.act(env._env)


__all__ = [
    "AnalyticController",
    "Controller",
    "ConfigError",
    "Policy",
    "PoseRegulationEnv",
    "to_body_twist",
    "to_wheel_commands",
]
