# Fig. 3a's SSRL: the SSRL-style learner (docs/algorithms.md "SSRL-style") without the paper's tools: goals
# uniform over the training range, zero-mean Gaussian exploration noise (sigma 0.3, as BL).
preset: ssrl
description: "SSRL-style imitation of the best episodes, no tools (the paper's Fig. 3a)"
algorithm: ssrl
noise:
  kind: gaussian
curriculum:
  difficulty_manager: false
