# ours_plus with Table I's learning rates (1e-4) instead of 1e-3.
td3:
  actor_lr: 0.0001
  critic_lr: 0.0001
