# What the shipped ours_deploy policy has around it on the robot beyond its training
# environment (docs/control.md "Smoothness"): a steering deadband of 0.2 rad, so that the
# steering motors ignore the policy's swings of less than 11.5 degrees. Set after training with
#   serl export --policy RUN/best.model --format policy --env data/policies/ours_deploy_env.yaml \
#                --out data/policies/ours_deploy.policy
# Measured on the shipped policy (serl compare, test200, ODE, four scenarios): steering reversals
# per episode 48.9 -> 21.9, success and time unchanged (docs/results.md "Controllers to deploy").
env:
  steer_deadband_rad: 0.2
