# ours_plus (goal relabeling, future, k = 4; 4 TD3 updates per environment step) with the ideal
# reference slowing down over 0.25 m as in ours_fast (docs/results.md "Arrival time"), TD3's
# learning rates at 1e-3 instead of Table I's 1e-4 (docs/results.md "Learning rate"), and rigid
# wheel commands: the policy's four wheels driven as their least-squares twist, so that they
# cannot lock the robot by pushing against each other (docs/paper.md "Action"). With rigid
# wheels the paper's own 14-value observation learns best, so this preset uses it, not the
# default paper_steer (docs/results.md "Rigid wheel commands").
# Measured on ODE, seeds 1-5, 200 episodes (AMD EPYC family 26, AVX-512): first passed
# evaluation at episode 43, 48, 43, 61, 49 (median 48), best test200 100% on every seed; with
# learning rates 3e-4 50, 53, 52, 60, 55 and 100, 99.5, 100, 100, 100%; with 3e-4, paper_steer and
# independent wheels 55, 49, 48, 58, 47 and 83.3 +- 2.5%.
preset: ours_plus_fast
description: "ours_plus with the ideal reference slowing down over 0.25 m, learning rates 1e-3, rigid wheel commands, the paper's observation"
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
