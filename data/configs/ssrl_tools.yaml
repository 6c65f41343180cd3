# Fig. 3b's SSRL: the SSRL-style learner with the Difficulty Manager and Episodic Noise.
preset: ssrl_tools
description: "SSRL-style + Difficulty Manager + Episodic Noise (the paper's Fig. 3b)"
algorithm: ssrl
noise:
  kind: episodic
curriculum:
  difficulty_manager: true
