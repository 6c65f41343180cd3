# ours_plus without goal relabeling (data/sweeps/sample_efficiency.yaml's ablation).
relabel:
  strategy: none
