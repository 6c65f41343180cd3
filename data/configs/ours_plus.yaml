# "ours" made sample-efficient (docs/algorithms.md "Beyond the paper: sample efficiency"): the
# paper's TD3 + Difficulty Manager + Episodic Noise, plus goal relabeling (HER, future, k = 4),
# four TD3 updates per environment step, the ideal reference slowing down over 0.25 m as in
# ours_fast (docs/results.md "Arrival time"), TD3's learning rates at 1e-3 instead of Table I's
# 1e-4 (docs/results.md "Learning rate"), and rigid wheel commands: the policy's four wheels
# driven as their least-squares twist, so that they cannot lock the robot by pushing against
# each other (docs/paper.md "Action"). With rigid wheels the paper's own 14-value observation
# learns best, so this preset uses it, not the default paper_steer (docs/results.md "Rigid wheel
# commands"). data/sweeps/sample_efficiency.yaml leaves each piece out in turn; docs/results.md
# "The sample-efficiency sweep" has what it measured.
preset: ours_plus
description: "ours + goal relabeling + 4 updates per step, the 0.25 m reference, learning rates 1e-3, rigid wheel commands, the paper's observation"
episodes: 200
env:
  ideal:
    slow_down_distance_m: 0.25
  wheel_commands: rigid
  observation: paper
td3:
  actor_lr: 0.001
  critic_lr: 0.001
relabel:
  strategy: future
  ratio: 4
training:
  gradient_steps: 4
