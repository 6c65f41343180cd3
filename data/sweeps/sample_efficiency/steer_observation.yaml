# ours_plus observing the steering angles as well (paper_steer, 22 values), as the other
# training presets do, instead of the paper's 14 values.
env:
  observation: paper_steer
