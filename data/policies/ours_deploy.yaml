# The shipped "ours_deploy" policy (data/configs/ours_deploy.yaml: ours_fast on the filtered
# pose, stopping at 0.6 of the tolerance, trained on a randomized robot, its steering averaged
# over 3 steps, CAPS in the actor loss), the best of seeds 1-3, for serl compare's default. The
# policy file carries its full provenance (config, seed, episode, git revision) in its header;
# this file says where it came from and how it tested.
policy: ours_deploy.policy
command: "serl train --preset ours_deploy --sim ode --seed 1 --threads 1 --out runs/ours_deploy_s1"
# The run recorded 72822fe-dirty: the CAPS code moved into agents/caps.{h,cc} but not yet
# committed, as it was then committed in aabb334; it ran the preset's keys from a config file
# (`preset: ours_deploy` + env.steer_average_steps 3 + td3.caps_* 1), whose resolved config
# differs from the preset's today only in the description.
source_revision: aabb334
model: models/ep000792_level10.policy
test200_success: 0.985      # serl eval --policy data/policies/ours_deploy.policy (ODE, goals/test200.csv)
seeds_test200_success: [0.985, 0.90, 0.94]   # seeds 1, 2, 3 (best model of each)
machine: "2-core AMD EPYC (family 25, AVX2), Debian 12, g++ 12.2, -O3 -march=native"
