# The paper's Fig. 4-5 study on the ODE robot: its four TD3 agents x 3 seeds, 1000 episodes
# each (docs/results.md, "The paper's study over seeds"). Run: serl sweep data/sweeps/paper_td3.yaml --out DIR
# [--jobs 2], or under mpirun; then serl plot DIR.
seeds: [1, 2, 3]
sim: ode
episodes: 1000
runs:
  ours: {preset: ours}
  bl: {preset: bl}
  bl_dm: {preset: bl_dm}
  bl_epn: {preset: bl_epn}
