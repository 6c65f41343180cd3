# The paper's "BL+Ep.N": TD3 with Episodic Noise, goals uniform over the training range.
preset: bl_epn
description: "TD3 + Episodic Noise (the paper's BL+Ep.N)"
noise:
  kind: episodic
curriculum:
  difficulty_manager: false
