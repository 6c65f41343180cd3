# The shipped "ours_deploy" policy (data/configs/ours_deploy.yaml: ours_plus — rigid wheel
# commands, the paper's observation — with the previous action observed, on the filtered pose,
# stopping at 0.6 of the tolerance, trained on a randomized robot, its steering averaged over 3
# steps and priced in eq. (1), CAPS in the actor loss, its rigid wheels paced and a speed gain of
# 1.25), the best of seeds 1-3 (each run's best.model; all three in docs/results.md "Controllers
# to deploy"), for serl compare's default. The policy file carries its full provenance (config,
# seed, episode, git revision) in its header; this file says where it came from and how it tested.
policy: ours_deploy.policy
command: "serl train --preset ours_deploy --sim ode --seed 3 --threads 1 --out runs/ours_deploy_s3"
# then the steering deadbands and the 0.8 stop of data/policies/ours_deploy_env.yaml put into
# its environment:
after_training: "serl export --policy runs/ours_deploy_s3/best.model --format policy --env data/policies/ours_deploy_env.yaml --out data/policies/ours_deploy.policy"
# The policy file comes from those commands run at 508d98e (clean). Seeds 1-3 were first
# trained as `serl train --config C` with C = {preset: ours_deploy, env: {reward: {steer_change:
# 0.075}}} before the preset took that key on; the rerun of seed 3 with the preset wrote the
# same episodes.csv, tests.csv and checkpoint byte for byte.
source_revision: 508d98e
model: models/ep000115_level1.policy
test200_success: 0.995      # serl eval --policy data/policies/ours_deploy.policy (ODE, goals/test200.csv)
compare_test200: "99.5 / 98.5 / 99.5 / 99.0% nominal / mismatch / wheel-fault / noise, median 3.70 s, 19.7 steering reversals per episode (71.1 before the deadbands and the 0.8 stop)"
seeds_compare_test200_median_s: [4.10, 3.60, 3.70]   # seeds 1, 2, 3 (best model of each, with ours_deploy_env.yaml)
seeds_compare_test200_reversals: [30.8, 20.9, 19.7]   # the same runs
seeds_test200_success: [1.0, 1.0, 1.0]   # seeds 1, 2, 3 (the test protocol's, best model of each)
machine: "2-core AMD EPYC (family 26, AVX-512), Debian 12, g++ 12.2, -O3 -march=native"
