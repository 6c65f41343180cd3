# ours_plus with each wheel driven as the policy commands it (the paper's action), not as
# the least-squares twist of the four.
env:
  wheel_commands: independent
