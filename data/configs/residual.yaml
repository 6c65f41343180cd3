# Residual RL: "ours" (TD3 + DM + Episodic Noise) learning a correction on top of the analytic
# controller. The env applies clip(a_analytic + scale * a_agent); the base uses the gains
# below (= data/controllers/analytic.yaml, which serl tune wrote; a test keeps them equal) and
# the run's robot file.
preset: residual
description: "TD3 + DM + Episodic Noise as a residual on the tuned analytic controller"
td3:
  actor_zero_last_layer: true  # the first policy is exactly the analytic controller
noise:
  kind: episodic
curriculum:
  difficulty_manager: true
residual:
  enabled: true
  scale: 0.3
analytic:
  position_gain_per_s: 10
  heading_gain_per_s: 9.9994999999999994
