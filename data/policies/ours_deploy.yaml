# The shipped "ours_deploy" policy (data/configs/ours_deploy.yaml: ours_plus — rigid wheel
# commands, the paper's observation — with the previous action observed, on the filtered pose,
# stopping at 0.6 of the tolerance, trained on a randomized robot, its steering averaged over 3
# steps, CAPS in the actor loss, its rigid wheels paced and a speed gain of 1.25), the best of
# seeds 1-3 (each run's best.model; all three in docs/results.md "Controllers to deploy"), for
# serl compare's default. The policy file carries its full provenance (config, seed, episode,
# git revision) in its header; this file says where it came from and how it tested.
policy: ours_deploy.policy
command: "serl train --preset ours_deploy --sim ode --seed 3 --threads 1 --out runs/ours_deploy_s3"
# then the steering deadbands and the 0.8 stop of data/policies/ours_deploy_env.yaml put into
# its environment:
after_training: "serl export --policy runs/ours_deploy_s3/best.model --format policy --env data/policies/ours_deploy_env.yaml --out data/policies/ours_deploy.policy"
# The policy file comes from that command run at 5c2765e (clean), exported again on 22 December
# 2026 with the cross-speed band added to ours_deploy_env.yaml. It was first trained as
# `serl train --config C` with C = {preset: ours_deploy} + the two keys the preset took on
# afterwards (env.wheel_commands: rigid_paced, env.action_speed_gain: 1.25), from the tree of
# a8d37d5 before that commit; the rerun with the preset wrote the same episodes.csv, tests.csv
# and checkpoint byte for byte, and its best model differs from the first run's only in the
# provenance text.
source_revision: 5c2765e
model: models/ep000115_level1.policy
test200_success: 1.0        # serl eval --policy data/policies/ours_deploy.policy (ODE, goals/test200.csv)
compare_test200: "100 / 100 / 99.5 / 100% nominal / mismatch / wheel-fault / noise, median 3.625 s, 24.9 steering reversals per episode (64.5 before the deadbands and the 0.8 stop)"
seeds_compare_test200_median_s: [3.75, 4.05, 3.625]   # seeds 1, 2, 3 (best model of each, with ours_deploy_env.yaml)
seeds_compare_test200_reversals: [30.5, 29.8, 24.9]   # the same runs
seeds_test200_success: [1.0, 1.0, 1.0]   # seeds 1, 2, 3 (the test protocol's, best model of each)
machine: "2-core AMD EPYC (family 26, AVX-512), Debian 12, g++ 12.2, -O3 -march=native"
