# "Ours" with Table I taken literally: "actor update rate 125" as the policy delay, i.e. the
# actor and the targets are updated once every 125 critic updates.
preset: paper
description: "Ours with Table I as written (policy_delay 125)"
td3:
  policy_delay: 125
noise:
  kind: episodic
curriculum:
  difficulty_manager: true
