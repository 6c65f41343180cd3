# ours_plus with TD3's learning rates at 3e-4 (the rate of TD3's reference code) instead of
# 1e-3.
td3:
  actor_lr: 0.0003
  critic_lr: 0.0003
