# The shipped "ours" policy (TD3 + Difficulty Manager + Episodic Noise) for serl compare and
# serl eval on a fresh clone. The policy file carries its full provenance (config, seed,
# episode, git revision) in its header; this file says where it came from and how it tested.
policy: ours.policy
command: "serl train --preset ours --sim ode --seed 1 --out runs/ours_s1"
source_revision: 40ff414  # the binary's; the run itself recorded e23ff54-dirty, the tree when it started (fixed since)
model: models/ep000932_level5.policy
test200_success: 0.925      # serl eval --policy data/policies/ours.policy (ODE, goals/test200.csv)
machine: "2-core AMD EPYC, Debian 12, g++ 12.2, -O3 -march=native"
