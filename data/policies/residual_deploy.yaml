# The shipped "residual_deploy" policy (data/configs/residual_deploy.yaml: the analytic base plus
# a TD3 residual, on the filtered pose, stopping at 0.6 of the tolerance), the best of seeds 1-3,
# for serl compare's default. Trained again on 22 December 2026 on the re-tuned base gains
# (data/controllers/analytic.yaml). Its residual is still near zero: the test protocol's best
# model is the first 100% one, saved at episode 10, and its compare table is its base's to the
# last digit (seed 3's too; seed 1's episode 26 is 0.05 s slower with mismatch: docs/results.md
# "The analytic controller re-tuned").
policy: residual_deploy.policy
command: "serl train --preset residual_deploy --sim ode --seed 2 --threads 1 --out runs/residual_deploy_s2"
source_revision: c9651f4  # clean; the same episodes.csv and tests.csv as a run from the tree of 7aed211 with the grid stage not yet committed
model: models/ep000010_level0.policy
test200_success: 1.0        # serl eval --policy data/policies/residual_deploy.policy (ODE, goals/test200.csv)
seeds_test200_success: [1.0, 1.0, 1.0]   # seeds 1, 2, 3 (best model of each)
compare_test200: "100 / 100 / 100 / 100% nominal / mismatch / wheel-fault / noise, median 3.25 s, 7.3 steering reversals per episode"
machine: "2-core AMD EPYC, Debian 12, g++ 12.2, -O3 -march=native"
