# ours_plus with one TD3 update per environment step, as ours.
training:
  gradient_steps: 1
