"""serl.Controller replays what the environment's controller did, step for step, to the bit."""

import os

import pytest

import serl

DATA = os.environ.get("SERL_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "../../data"))
POLICIES = ["ours", "ours_deploy", "residual_deploy"]


def drive(env, goal, steps):
    """Runs the environment's own policy toward goal; (measurement, wheel_commands) per step."""
    env.reset(seed=3, options={"goal": goal})
    record = []
    for _ in range(steps):
        _, _, terminated, truncated, info = env.step(env.policy_action())
        record.append((info["measurement"], info["wheel_commands"]))
        if terminated or truncated:
            break
    return record


@pytest.mark.parametrize("name", POLICIES)
def test_the_controller_replays_the_environments_commands_bit_for_bit(name):
    path = os.path.join(DATA, "policies", name + ".policy")
    env = serl.PoseRegulationEnv(sim="ode", policy=path)
    controller = serl.Controller(policy=path)
    for goal in [(1.0, 0.5, 0.8), (-0.6, 1.2, -2.0)]:
        record = drive(env, goal, 60)
        controller.reset(goal)
        for measurement, commands in record:
            replayed = controller.update(measurement["time_s"], measurement["pose"],
                                         measurement["wheels"])
            assert controller.driving, controller.stop_reason
            assert replayed == [tuple(c) for c in commands]


def test_the_analytic_controller_replays_the_environment_driven_by_the_analytic_law():
    env = serl.PoseRegulationEnv(sim="ode")
    law = serl.AnalyticController()
    controller = serl.Controller(gains=os.path.join(DATA, "controllers", "analytic.yaml"))
    env.reset(seed=1, options={"goal": (0.8, -0.4, 1.0)})
    controller.reset((0.8, -0.4, 1.0))
    for _ in range(40):
        _, _, terminated, _, info = env.step(law.act(env))
        m = info["measurement"]
        assert controller.update(m["time_s"], m["pose"], m["wheels"]) == [
            tuple(c) for c in info["wheel_commands"]]
        if terminated:
            break


def test_a_stale_repeated_or_non_finite_measurement_stops_the_wheels_and_says_why():
    controller = serl.Controller(policy=os.path.join(DATA, "policies", "ours_deploy.policy"))
    controller.reset((1.0, 0.0, 0.0))
    wheels = [(0.1, 0.0)] * 4
    controller.update(0.0, (0.0, 0.0, 0.0), wheels)
    assert controller.driving
    cases = [(0.0, (0.0, 0.0, 0.0), "not_newer"), (0.05, (float("nan"), 0.0, 0.0),
             "non_finite_reading"), (5.0, (0.0, 0.0, 0.0), "stale")]
    for time_s, pose, reason in cases:
        commands = controller.update(time_s, pose, wheels)
        assert not controller.driving and controller.stop_reason == reason
        assert all(spin == 0.0 for _, spin in commands)
    controller.deactivate()
    controller.update(5.05, (0.0, 0.0, 0.0), wheels)
    assert controller.stop_reason == "inactive"


def test_bad_controller_files_raise_config_errors():
    with pytest.raises(serl.ConfigError):
        serl.Controller(policy="/nonexistent.policy")
    with pytest.raises(ValueError):
        serl.Controller(policy=os.path.join(DATA, "policies", "ours.policy")).update(
            0.0, (0, 0, 0), [(0, 0)] * 3)
