# The shipped "ours_deploy" policy (data/configs/ours_deploy.yaml: ours_plus — rigid wheel
# commands, the paper's observation — with the previous action observed, on the filtered pose,
# stopping at 0.6 of the tolerance, trained on a randomized robot, its steering averaged over 3
# steps and priced in eq. (1), CAPS in the actor loss, its rigid wheels paced and a speed gain of
# 1.25, its ideal reference slowing down over 0.1 m and 0.2 rad), the best of seeds 1-3 (each
# run's best.model; all three in docs/results.md "Controllers to deploy"), for serl compare's
# default. The policy file carries its full provenance (config, seed, episode, git revision) in
# its header; this file says where it came from and how it tested.
policy: ours_deploy.policy
command: "serl train --preset ours_deploy --sim ode --seed 1 --threads 1 --out runs/ours_deploy_s1"
# then the steering deadbands of data/policies/ours_deploy_env.yaml put into its environment:
after_training: "serl export --policy runs/ours_deploy_s1/best.model --format policy --env data/policies/ours_deploy_env.yaml --out data/policies/ours_deploy.policy"
# The policy file comes from those commands run at a28d68a (clean). Seeds 1 and 3 were first
# trained as `serl train --config C` with C = {preset: ours_deploy} + the keys the preset took on
# afterwards (env.ideal: {slow_down_distance_m: 0.1, slow_down_angle_rad: 0.2},
# env.reward.steer_change: 0.1); the rerun of seed 1 with the preset wrote the same episodes.csv,
# tests.csv and checkpoint byte for byte.
source_revision: a28d68a
model: models/ep000069_level1.policy
test200_success: 0.99       # serl eval --policy data/policies/ours_deploy.policy (ODE, goals/test200.csv)
compare_test200: "99.0 / 99.0 / 97.0 / 100% nominal / mismatch / wheel-fault / noise, median 3.50 s, 18.4 steering reversals per episode, with the encoders' yaw rate in the observation (serl::Controller); 99.0 / 99.5 / 97.0 / 99.5%, 3.45 s, 17.8 on the chassis yaw rate it was trained on (docs/results.md)"
seeds_compare_test200_median_s: [3.45, 3.70, 3.70]   # seeds 1, 2, 3 (best model of each, with ours_deploy_env.yaml)
seeds_compare_test200_reversals: [17.8, 19.3, 32.7]   # the same runs
seeds_test200_success: [1.0, 1.0, 1.0]   # seeds 1, 2, 3 (the test protocol's, best model of each)
machine: "2-core AMD EPYC (family 26, AVX-512), Debian 12, g++ 12.2, -O3 -march=native"
