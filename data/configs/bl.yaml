# The paper's baseline "BL": vanilla TD3, goals uniform over the training range, zero-mean
# Gaussian noise. Models are saved every 500 episodes (it never passes an evaluation in the
# paper; evaluations are still run and logged when their criteria hold).
preset: bl
description: "vanilla TD3 (the paper's BL)"
noise:
  kind: gaussian
curriculum:
  difficulty_manager: false
