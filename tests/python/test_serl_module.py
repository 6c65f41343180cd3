"""The Python module against its promises: Gymnasium's API, seeding, termination, truncation,
errors as exceptions with serl's messages. Run by CTest (tests/CMakeLists.txt)."""

import os

import numpy as np
import pytest

import serl

DATA = os.environ["SERL_TEST_DATA_DIR"]
POLICY = os.path.join(DATA, "policies", "ours.policy")


def make(**kw):
    return serl.PoseRegulationEnv(sim="kinematic", **kw)


def test_spaces_and_shapes_are_gymnasiums():
    env = make()
    assert env.observation_space.shape == (22,)
    assert env.observation_space.dtype == np.float64
    assert env.action_space.shape == (12,)
    assert float(env.action_space.low.min()) == -1.0 and float(env.action_space.high.max()) == 1.0
    obs, info = env.reset(seed=1)
    assert obs.dtype == np.float64 and obs.shape == (22,)
    assert env.observation_space.contains(obs)
    assert len(info["goal"]) == 3
    obs, reward, terminated, truncated, info = env.step(np.zeros(12))
    assert obs.shape == (22,) and obs.dtype == np.float64
    assert isinstance(reward, float) and reward < 0.0
    assert terminated is False and truncated is False
    assert {"distance_m", "angle_rad", "truncation"} <= set(info)


def test_same_seed_same_trajectory_other_seed_other_goal():
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(30, 12))

    def run(seed):
        env = make()
        obs, info = env.reset(seed=seed)
        out = [obs]
        for a in actions:
            out.append(env.step(a)[0])
        return info["goal"], np.stack(out)

    goal_a, traj_a = run(7)
    goal_b, traj_b = run(7)
    goal_c, _ = run(8)
    assert goal_a == goal_b
    assert np.array_equal(traj_a, traj_b)
    assert goal_a != goal_c
    # reset() without a seed continues the seeded stream: a new goal, reproducibly.
    env1, env2 = make(), make()
    env1.reset(seed=3)
    env2.reset(seed=3)
    assert env1.reset()[1]["goal"] == env2.reset()[1]["goal"]


def test_the_analytic_controller_drives_to_a_given_goal_and_terminates():
    env = make()
    controller = serl.AnalyticController()
    obs, info = env.reset(seed=2, options={"goal": (1.0, -0.5, 0.7)})
    assert info["goal"] == (1.0, -0.5, 0.7)
    for step in range(env.max_episode_steps):
        obs, reward, terminated, truncated, info = env.step(controller.act(env))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["distance_m"] < 0.05 and info["angle_rad"] < 0.05
    x, y, theta = env.true_pose
    assert abs(x - 1.0) < 0.06 and abs(y + 0.5) < 0.06 and abs(theta - 0.7) < 0.06


def test_step_reports_the_wheel_commands_the_motors_were_told():
    env = make()
    env.reset(seed=2, options={"goal": (1.0, 0.0, 0.0)})
    *_, info = env.step(np.zeros(12))  # zero speeds: no wheel driven
    assert len(info["wheel_commands"]) == 4
    assert all(spin == 0.0 for _, spin in info["wheel_commands"])
    *_, info = env.step(serl.AnalyticController().act(env))  # straight ahead to (1, 0)
    for steer, spin in info["wheel_commands"]:
        assert np.isfinite(steer) and spin > 0.0


def test_episodes_are_truncated_at_the_step_limit():
    env = make()
    env.reset(seed=4, options={"goal": (3.0, 0.0, 0.0)})
    for step in range(env.max_episode_steps):
        _, _, terminated, truncated, info = env.step(np.zeros(12))  # never moves
        assert not terminated
        if truncated:
            break
    assert truncated and step + 1 == env.max_episode_steps
    assert info["truncation"] == "time_limit"


def test_policy_acts_on_one_observation_or_a_batch():
    policy = serl.Policy(POLICY)
    env = make()
    obs, _ = env.reset(seed=5)
    one = policy.act(obs)
    assert one.shape == (12,) and one.dtype == np.float64
    batch = policy.act(np.stack([obs, obs, obs]))
    assert batch.shape == (3, 12)
    assert np.array_equal(batch[1], one)  # each row through the same loop
    assert np.all(np.abs(one) <= 1.0)  # tanh output
    assert "serl_policy:" in policy.provenance


def test_the_policy_on_the_environments_observation_is_its_controllers_action_to_the_bit():
    policy = serl.Policy(POLICY)
    env = make(policy=POLICY)
    obs, _ = env.reset(seed=2, options={"goal": (1.0, -0.5, 0.7)})
    for _ in range(20):
        action = env.policy_action()
        assert np.array_equal(policy.act(obs), action)
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break


def test_kinematics_round_trip():
    wheels = serl.to_wheel_commands((0.3, 0.2, 0.4))
    assert len(wheels) == 4
    vx, vy, w = serl.to_body_twist(wheels)
    assert (vx, vy, w) == pytest.approx((0.3, 0.2, 0.4), abs=1e-9)


def test_errors_are_exceptions_with_serls_message(tmp_path):
    with pytest.raises(serl.ConfigError, match="nonexistent.yaml: cannot open"):
        make(robot="/nonexistent.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nchassis: {length_m: -1}\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        make(robot=str(bad))
    env = make()
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"expected shape \(12,\)"):
        env.step(np.zeros(8))
    action = np.zeros(12)
    action[3] = np.nan
    with pytest.raises(ValueError, match=r"action\[3\]: expected a finite number"):
        env.step(action)
    with pytest.raises(ValueError, match="goal"):
        env.reset(options={"goal": (1.0, float("inf"), 0.0)})
    with pytest.raises(ValueError, match="more than 1000 m"):
        env.reset(options={"goal": (1e6, 0.0, 0.0)})
    with pytest.raises(serl.ConfigError, match="expected 'ode' or 'kinematic'"):
        serl.PoseRegulationEnv(sim="mujoco")
    with pytest.raises(ValueError, match="observation"):
        serl.Policy(POLICY).act(np.zeros(5))


def test_a_config_naming_a_shipped_preset_builds_on_it(tmp_path):
    # preset: residual means the residual preset: its analytic base drives under zero actions.
    config = tmp_path / "residual.yaml"
    config.write_text("preset: residual\n")
    env = make(config=str(config))
    env.reset(seed=2, options={"goal": (1.0, -0.5, 0.7)})
    for step in range(env.max_episode_steps):
        _, _, terminated, truncated, _ = env.step(np.zeros(12))
        if terminated or truncated:
            break
    assert terminated and not truncated


def test_non_finite_inputs_and_unknown_options_are_refused():
    for bad in [(float("nan"), 0.0, 0.0), (0.0, float("inf"), 0.0)]:
        with pytest.raises(ValueError):
            serl.to_wheel_commands(bad)
    with pytest.raises(ValueError):
        serl.to_body_twist([(0.0, float("inf"))] + [(0.0, 0.0)] * 3)
    env = serl.PoseRegulationEnv(sim="kinematic")
    with pytest.raises(ValueError, match="unknown key"):
        env.reset(options={"goall": (1.0, 0.0, 0.0)})
    with pytest.raises(ValueError, match="expected a dict"):
        env.reset(options=[1])
    with pytest.raises(serl.ConfigError):
        serl.Policy(os.path.join(os.path.dirname(__file__), "test_serl_module.py"))
