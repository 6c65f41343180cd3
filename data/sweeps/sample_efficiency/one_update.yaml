# ours_plus with one TD3 update per environment step, as ours (data/sweeps/sample_efficiency.yaml's ablation).
training:
  gradient_steps: 1
