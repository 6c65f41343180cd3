# The shipped "ours_deploy" policy (data/configs/ours_deploy.yaml: ours_fast on the filtered
# pose, stopping at 0.6 of the tolerance, trained on a randomized robot), the best of seeds 1-3,
# for serl compare's default. The policy file carries its full provenance (config, seed,
# episode, git revision) in its header; this file says where it came from and how it tested.
policy: ours_deploy.policy
command: "serl train --preset ours_deploy --sim ode --seed 1 --threads 1 --out runs/ours_deploy_s1"
source_revision: 7a1cb1b  # the tree the run recorded (7a1cb1b-dirty: these presets not yet committed); training bits unchanged since (seed 1 retrained identically; 40-episode ours bits checked at b780805)
model: models/ep000668_level5.policy
test200_success: 0.99       # serl eval --policy data/policies/ours_deploy.policy (ODE, goals/test200.csv)
seeds_test200_success: [0.99, 0.965, 0.96]   # seeds 1, 2, 3 (best model of each)
machine: "2-core AMD EPYC, Debian 12, g++ 12.2, -O3 -march=native"
