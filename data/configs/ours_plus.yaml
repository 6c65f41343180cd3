# "ours" made sample-efficient (docs/algorithms.md "Beyond the paper: sample efficiency"): the
# paper's TD3 + Difficulty Manager + Episodic Noise, plus goal relabeling (HER, future, k = 4)
# and four TD3 updates per environment step. Chosen on ODE, seed 1, 250-300 episodes
# (docs/results.md "Sample efficiency"): ours passes its first evaluation at episode 525,
# relabeling alone had not by 300, four updates per step alone had not by 120, both together
# passed at 182 (48k steps). n-step returns (td3.n_step: 3) and layer-normalized critics
# (td3.critic_layer_norm) on top passed at 183 and 171: no clear gain on that seed, so they
# stay off; data/sweeps/sample_efficiency.yaml measures the pieces over 5 seeds.
preset: ours_plus
description: "ours + goal relabeling (future, k = 4) + 4 TD3 updates per environment step"
episodes: 200
relabel:
  strategy: future
  ratio: 4
training:
  gradient_steps: 4
