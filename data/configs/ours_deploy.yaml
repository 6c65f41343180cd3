# ours_plus (TD3 + Difficulty Manager + Episodic Noise, goal relabeling, 4 updates per step,
# the 0.25 m reference, rigid wheel commands, the paper's observation; learning rates 3e-4
# rather than ours_plus's 1e-3) with
# what a robot needs on top of the paper (docs/control.md "Deploy presets"): the policy sees the
# pose filter's estimate (wheel odometry fused with the pose sensor, eq. K8) instead of the raw
# sensor, and its own previous action; it stops at 0.6 of the tolerance on that estimate; it
# trains on a randomized robot — every episode draws wheel radii (±3%), steering offsets
# (±0.03 rad), extra pose noise (up to 5 mm / 0.01 rad) and, with probability 0.15, one dead
# drive motor (evaluations and the test protocol keep the nominal robot). Against chatter every
# wheel's steering command is the binomial mean of the policy's last 3 (docs/control.md
# "Smoothness") and the actor loss carries CAPS' two terms at weight 1 (docs/algorithms.md).
# For time, its rigid wheels are paced — the least-squares twist of the four wheels the policy
# asks for, scaled so that its fastest wheel moves as fast as the fastest ask — and a speed
# output reaches the wheel-speed limit at 0.8 (docs/control.md "Time"). Eq. (1) prices the
# commanded steering's change at 0.1 per radian (env.reward.steer_change), and its ideal
# reference slows down over 0.1 m and 0.2 rad, as residual_deploy's (docs/results.md
# "Controllers to deploy" has its seeds against the deploy targets).
preset: ours_deploy
description: "ours_plus on the filtered pose with the previous action, stopping at 0.6 of the tolerance, randomized robot, steering averaged and priced, CAPS, paced rigid wheels with a speed gain"
episodes: 400
env:
  observation: paper
  previous_action: true
  wheel_commands: rigid_paced
  action_speed_gain: 1.25
  steer_average_steps: 3
  ideal:
    slow_down_distance_m: 0.1
    slow_down_angle_rad: 0.2
  pose_estimate: filtered
  stop_tolerance_scale: 0.6
  reward:
    steer_change: 0.1
plant:
  randomize:
    radius_scale: 0.03
    steer_offset_rad: 0.03
    pose_noise_m: 0.005
    pose_noise_rad: 0.01
    dead_motor_probability: 0.15
td3:
  actor_lr: 0.0003
  critic_lr: 0.0003
  caps_temporal_weight: 1
  caps_spatial_weight: 1
relabel:
  strategy: future
  ratio: 4
training:
  gradient_steps: 4
