# ours_plus (goal relabeling, future, k = 4; 4 TD3 updates per environment step) with the ideal
# reference slowing down over 0.25 m as in ours_fast (docs/results.md "Arrival time"), and TD3's
# learning rates at 3e-4 instead of Table I's 1e-4 (docs/results.md "Learning rate").
# Measured on ODE, seeds 1-5, 200 episodes (AMD EPYC, AVX2): first passed evaluation at episode
# 48, 60, 77, 63, 51 (median 60; 15-19k steps; the paper's is at 135), best test200 94.0, 85.0,
# 90.0, 95.0, 86.0% (90.0 +- 4.5%). With 1e-4 (seed 1, same machine): 102 and 73.0%; with 1e-3
# (seeds 1-2): 52, 35 and 84.5, 80.5%.
preset: ours_plus_fast
description: "ours_plus with the ideal reference slowing down over 0.25 m, learning rates 3e-4"
episodes: 200
env:
  ideal:
    slow_down_distance_m: 0.25
td3:
  actor_lr: 0.0003
  critic_lr: 0.0003
relabel:
  strategy: future
  ratio: 4
training:
  gradient_steps: 4
