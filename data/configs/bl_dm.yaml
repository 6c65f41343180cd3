# The paper's "BL+DM": TD3 with the Difficulty Manager, zero-mean Gaussian noise.
preset: bl_dm
description: "TD3 + Difficulty Manager (the paper's BL+DM)"
noise:
  kind: gaussian
curriculum:
  difficulty_manager: true
