# residual with what a robot needs on top of the paper (docs/control.md "Deploy presets"): every controller in it — the analytic base and the learned residual — sees the
# pose filter's estimate (wheel odometry fused with the pose sensor, eq. K8) instead of the raw
# sensor, and stops at 0.6 of the tolerance on that estimate, so that a few mm of estimate error
# still leave the true pose inside the tolerance. The ideal reference slows down over 0.1 m and
# 0.2 rad (gains of 10/s and 12.8/s; the base's are 10/s and 10/s).
preset: residual_deploy
description: "residual on the filtered pose, stopping at 0.6 of the tolerance"
episodes: 400
td3:
  actor_zero_last_layer: true  # the first policy is exactly the base
noise:
  kind: episodic
curriculum:
  difficulty_manager: true
residual:
  enabled: true
  scale: 0.3
analytic:  # = data/controllers/analytic.yaml (a test keeps them equal)
  position_gain_per_s: 10
  heading_gain_per_s: 9.9994999999999994
env:
  pose_estimate: filtered
  stop_tolerance_scale: 0.6
  ideal:
    slow_down_distance_m: 0.1
    slow_down_angle_rad: 0.2
