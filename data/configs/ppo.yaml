# Fig. 3a's PPO: PPO without the paper's tools. Goals uniform over the training range, no
# added noise (PPO explores with its own Gaussian policy, log sigma learned). Hyperparameters:
# Stable-Baselines3's PPO defaults except gamma (docs/algorithms.md); the paper reports one of
# "several hyperparameter configurations" and does not list it.
preset: ppo
description: "PPO, no tools (the paper's Fig. 3a)"
algorithm: ppo
noise:
  kind: none
curriculum:
  difficulty_manager: false
