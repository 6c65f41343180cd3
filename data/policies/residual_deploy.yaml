# The shipped "residual_deploy" policy (data/configs/residual_deploy.yaml: the analytic base plus
# a TD3 residual, on the filtered pose, stopping at 0.6 of the tolerance), the best of seeds 1-3,
# for serl compare's default. Its residual is still near zero: the test protocol's best model
# is the first 100% one, saved at episode 11 (later models are 100% too but slower; the note in
# docs/results.md "Controllers to deploy").
policy: residual_deploy.policy
command: "serl train --preset residual_deploy --sim ode --seed 1 --threads 1 --out runs/residual_deploy_s1"
source_revision: 7a1cb1b  # the tree the run recorded (7a1cb1b-dirty: these presets not yet committed)
model: models/ep000011_level0.policy
test200_success: 1.0        # serl eval --policy data/policies/residual_deploy.policy (ODE, goals/test200.csv)
seeds_test200_success: [1.0, 1.0, 1.0]   # seeds 1, 2, 3 (best model of each)
machine: "2-core AMD EPYC, Debian 12, g++ 12.2, -O3 -march=native"
