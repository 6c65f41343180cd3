# Fig. 3b's PPO: with the Difficulty Manager and Episodic Noise. The episodic noise enters as
# the mean offset of PPO's Gaussian exploration: a ~ N(mu(s) + scale * rho, sigma^2), rho drawn
# per episode as in the paper (the sigma of noise: is unused, PPO learns its own).
preset: ppo_tools
description: "PPO + Difficulty Manager + Episodic Noise (the paper's Fig. 3b)"
algorithm: ppo
noise:
  kind: episodic
curriculum:
  difficulty_manager: true
