# ours_plus (goal relabeling, future, k = 4; 4 TD3 updates per environment step) with the ideal
# reference slowing down over 0.25 m as in ours_fast (docs/results.md "Arrival time").
# Measured on ODE, seeds 1-3, 200 episodes: first passed evaluation at episode 80, 138, 87
# (102 +- 32; 24-34k steps; the paper's is at 135, ours_plus's at 178 +- 13 on 3 of 5 seeds),
# best test200 81.5 / 67.0 / 91.0% (80 +- 12%; ours_plus 52.6 +- 10.5%).
preset: ours_plus_fast
description: "ours_plus with the ideal reference slowing down over 0.25 m"
episodes: 200
env:
  ideal:
    slow_down_distance_m: 0.25
relabel:
  strategy: future
  ratio: 4
training:
  gradient_steps: 4
