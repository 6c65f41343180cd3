# What the shipped ours_deploy policy has around it on the robot beyond its training
# environment (docs/control.md "Smoothness"): a steering deadband of 0.2 rad, so that the
# steering motors ignore the policy's swings of less than 11.5 degrees, widened where the wheel
# is slow enough that a wider swing moves its contact point less than 0.2 of the wheel-speed
# limit sideways (steer_deadband_cross_speed). It stops at 0.6 of the tolerance on the filtered
# pose, as it trained (with the 0.1 m reference it no longer creeps through its last
# centimetres: a stop at 0.7 or 0.8 gave 3.45 and 3.425 s median, 97.5 and 95.0% with
# mismatch). Set after training with
#   serl export --policy RUN/best.model --format policy --env data/policies/ours_deploy_env.yaml \
#                --out data/policies/ours_deploy.policy
# Measured on the shipped policy (serl compare, test200, ODE, four scenarios): steering reversals
# per episode 56.7 -> 17.8 (22.1 with the angle band alone), median time 3.425 -> 3.45 s,
# success 100 / 99.5 / 100 / 100% -> 99.0 / 99.5 / 97.0 / 99.5% (docs/results.md "Controllers to
# deploy"), with a cross-speed band of 0.1. Since the bands read the speed a wheel is asked for,
# not what the cosine leaves it while it steers (docs/control.md "Smoothness"), 0.1 holds fewer
# steers: 20.5-21.8 reversals, 100% in all four. At 0.2: 17.0-18.4 reversals, 3.50 s, 100% in
# all four.
env:
  steer_deadband_rad: 0.2
  steer_deadband_cross_speed: 0.2
