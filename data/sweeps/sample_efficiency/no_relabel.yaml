# ours_plus without goal relabeling.
relabel:
  strategy: none
