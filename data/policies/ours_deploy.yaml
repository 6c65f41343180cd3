# The shipped "ours_deploy" policy (data/configs/ours_deploy.yaml: ours_plus, then named
# ours_plus_fast — rigid wheel commands, the paper's observation — with the previous action
# observed, on the filtered pose, stopping at 0.6 of the tolerance, trained on a randomized
# robot, its steering averaged over 3 steps, CAPS in the actor loss), the best model of seed 1
# (the run's best.model; seeds 1-3 in docs/results.md "Controllers to deploy"), for serl
# compare's default. The policy file carries its full provenance (config, seed, episode, git
# revision) in its header; this file says where it came from and how it tested.
policy: ours_deploy.policy
command: "serl train --preset ours_deploy --sim ode --seed 1 --threads 1 --out runs/ours_deploy_s1"
# then the steering deadband of data/policies/ours_deploy_env.yaml put into its environment:
after_training: "serl export --policy runs/ours_deploy_s1/best.model --format policy --env data/policies/ours_deploy_env.yaml --out data/policies/ours_deploy.policy"
# The run recorded 17aa4f9-dirty: the binary held the rigid wheel commands before they were
# committed in aacb30b (unchanged since). Built from accc37e with this preset, the first 40
# episodes of the same command are byte-identical to this run's.
source_revision: aacb30b
model: models/ep000075_level0.policy
test200_success: 1.0        # serl eval --policy data/policies/ours_deploy.policy (ODE, goals/test200.csv)
compare_test200: "100 / 100 / 100 / 100% nominal / mismatch / wheel-fault / noise, median 4.90 s, 21.9 steering reversals per episode (48.9 before the deadband)"
seeds_test200_success: [1.0, 1.0, 1.0]   # seeds 1, 2, 3 (best model of each)
machine: "2-core AMD EPYC (family 26, AVX-512), Debian 12, g++ 12.2, -O3 -march=native"
