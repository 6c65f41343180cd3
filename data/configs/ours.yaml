# "Ours" of the paper (§IV): TD3 + Difficulty Manager + Episodic Noise, with Table I's values.
# These are also serl's built-in defaults (apps/io/include/serl/io/train_config.h and
# control/include/serl/control/env_config.h); a test keeps this file and the defaults equal.
# Keys absent here keep their defaults; the resolved config of a run is written to its
# directory as config.yaml.
#
# Table I's "actor update rate 125" is read here as TD3's usual schedule: one gradient update
# per environment step, the actor and targets updated every policy_delay = 2 critic updates.
# The preset "paper" takes the literal reading, policy_delay = 125.
#
# Departure from the paper: the observation adds sin/cos of the four steering angles
# (paper_steer, 22 values; the paper's 14 do not show where the wheels point). Measured on ODE,
# 1000 episodes, seeds 1-3: 92.5%, 95.0%, 97.5% on test200, against 56.5%, 29.5%, 59.5% with
# the paper's observation. Every preset uses it, so the ablation stays like for like.
preset: ours
description: "TD3 + Difficulty Manager + Episodic Noise (the paper's Ours)"
episodes: 1000
env:
  observation: paper_steer
td3:
  actor_hidden: [512, 256]
  critic_hidden: [512, 256]
  actor_lr: 0.0001
  critic_lr: 0.0001
  gamma: 0.95
  tau: 0.1
  batch_size: 32
  policy_delay: 2
replay:
  capacity: 50000
  prioritized: true
  alpha: 0.5
  beta: 0.4
noise:
  kind: episodic
  sigma: 0.3
  decay: 0.99
curriculum:
  difficulty_manager: true
  window: 10
  eta: 0.1
  initial_distance_m: 0.6
  distance_step_m: 0.4
  initial_angle_rad: 0.75
  angle_step_rad: 0.6
  max_goal_distance_m: 4.0
  pass_fraction: 0.85
