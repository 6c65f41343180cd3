# What the shipped ours_deploy policy has around it on the robot beyond its training
# environment (docs/control.md "Smoothness", "Pose estimate"): a steering deadband of 0.2 rad,
# so that the steering motors ignore the policy's swings of less than 11.5 degrees, widened
# where the wheel is slow enough that a wider swing moves its contact point less than 0.1 of
# the wheel-speed limit sideways (steer_deadband_cross_speed), and a stop at 0.8 of the
# tolerance on the filtered pose instead of the 0.6 it trained with, so that it does not creep
# through its last two centimetres. Set after training with
#   serl export --policy RUN/best.model --format policy --env data/policies/ours_deploy_env.yaml \
#                --out data/policies/ours_deploy.policy
# Measured on the shipped policy (serl compare, test200, ODE, four scenarios): steering reversals
# per episode 71.1 -> 19.7 (50.8 with the angle band alone, 26.6 with the 0.8 stop as well),
# median time 3.95 -> 3.70 s, success 100 / 100 / 100 / 100% -> 99.5 / 98.5 / 99.5 / 99.0%
# (docs/results.md "Controllers to deploy").
env:
  steer_deadband_rad: 0.2
  stop_tolerance_scale: 0.8
  steer_deadband_cross_speed: 0.1
