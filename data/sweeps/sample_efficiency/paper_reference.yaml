# ours_plus with the paper's ideal reference, slowing down over 0.5 m instead of 0.25 m.
env:
  ideal:
    slow_down_distance_m: 0.5
