# What the shipped ours_deploy policy has around it on the robot beyond its training
# environment (docs/control.md "Smoothness", "Pose estimate"): a steering deadband of 0.2 rad,
# so that the steering motors ignore the policy's swings of less than 11.5 degrees, and a stop
# at 0.8 of the tolerance on the filtered pose instead of the 0.6 it trained with, so that it
# does not creep through its last two centimetres. Set after training with
#   serl export --policy RUN/best.model --format policy --env data/policies/ours_deploy_env.yaml \
#                --out data/policies/ours_deploy.policy
# Measured on the shipped policy (serl compare, test200, ODE, four scenarios): steering reversals
# per episode 64.5 -> 31.5 (36.0 with the deadband alone), median time 3.65 -> 3.60 s, success
# 100 / 100 / 100 / 100% -> 100 / 99.5 / 99.5 / 99.5% (docs/results.md "Controllers to deploy").
env:
  steer_deadband_rad: 0.2
  stop_tolerance_scale: 0.8
