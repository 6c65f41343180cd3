# "ours" with an ideal reference that slows down over 0.25 m instead of 0.5 m (a gain of 4/s on
# the distance, like the tuned analytic controller's 4.69/s; docs/results.md "Arrival time").
# Everything else is the paper's ours. Measured on ODE, seeds 1-3, 1000 episodes: first passed
# evaluation at episode 302 +- 30 (ours: 452 +- 100), a model >= 95% on test200 on every seed
# (first at 799 +- 138), best 97.3 +- 1.0% (ours 95.0 +- 2.5%), median time to goal on test200
# 4.5 s (ours 5.75 s, the analytic controller 3.30 s).
preset: ours_fast
description: "ours with the ideal reference slowing down over 0.25 m (eq. K6's d_slow)"
env:
  ideal:
    slow_down_distance_m: 0.25
