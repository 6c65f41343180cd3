# The sample-efficiency study (docs/results.md "Sample efficiency"): ours, ours_plus and an
# ablation leaving each of ours_plus's pieces out in turn (goal relabeling, the 4 updates per
# step, the 0.25 m reference, rigid wheel commands, the paper's 14-value observation, the
# learning rates of 1e-3: Table I's 1e-4 and TD3's 3e-4); 5 seeds each, 200 episodes, ODE.
# Run: serl sweep data/sweeps/sample_efficiency.yaml --out DIR [--jobs 2]; then serl plot DIR.
seeds: [1, 2, 3, 4, 5]
sim: ode
episodes: 200
runs:
  ours: {preset: ours}
  ours_plus: {preset: ours_plus}
  ours_plus_no_relabel: {preset: ours_plus, config: sweeps/sample_efficiency/no_relabel.yaml}
  ours_plus_one_update: {preset: ours_plus, config: sweeps/sample_efficiency/one_update.yaml}
  ours_plus_paper_reference: {preset: ours_plus, config: sweeps/sample_efficiency/paper_reference.yaml}
  ours_plus_independent_wheels: {preset: ours_plus, config: sweeps/sample_efficiency/independent_wheels.yaml}
  ours_plus_steer_observation: {preset: ours_plus, config: sweeps/sample_efficiency/steer_observation.yaml}
  ours_plus_paper_lr: {preset: ours_plus, config: sweeps/sample_efficiency/paper_lr.yaml}
  ours_plus_lr_3e-4: {preset: ours_plus, config: sweeps/sample_efficiency/lr_3e-4.yaml}
