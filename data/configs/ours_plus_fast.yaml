# ours_plus (goal relabeling, future, k = 4; 4 TD3 updates per environment step) with the ideal
# reference slowing down over 0.25 m as in ours_fast (docs/results.md "Arrival time"), TD3's
# learning rates at 3e-4 instead of Table I's 1e-4 (docs/results.md "Learning rate"), and rigid
# wheel commands: the policy's four wheels driven as their least-squares twist, so that they
# cannot lock the robot by pushing against each other (docs/paper.md "Action"; docs/results.md
# "Rigid wheel commands").
# Measured on ODE, seeds 1-5, 200 episodes (AMD EPYC family 26, AVX-512): first passed
# evaluation at episode 51, 51, 42, 41, 59 (median 51), best test200 98.5, 96.5, 95.5, 97.5,
# 95.0% (96.6 +- 1.4%); with independent wheel commands 55, 49, 48, 58, 47 and 87.5, 82.5, 83.5,
# 81.0, 82.0% (83.3 +- 2.5%).
preset: ours_plus_fast
description: "ours_plus with the ideal reference slowing down over 0.25 m, learning rates 3e-4, rigid wheel commands"
episodes: 200
env:
  ideal:
    slow_down_distance_m: 0.25
  wheel_commands: rigid
td3:
  actor_lr: 0.0003
  critic_lr: 0.0003
relabel:
  strategy: future
  ratio: 4
training:
  gradient_steps: 4
