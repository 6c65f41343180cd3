# The paper's Fig. 3 on the ODE robot: PPO and the SSRL-style learner without and with the
# tools, 3 seeds, 2000 episodes (at most 800k steps; the paper's horizon is 600k). TD3's bl and
# ours come from paper_td3.yaml: plot both sweep directories together (serl plot DIR1 DIR2).
seeds: [1, 2, 3]
sim: ode
episodes: 2000
runs:
  ppo: {preset: ppo}
  ppo_tools: {preset: ppo_tools}
  ssrl: {preset: ssrl}
  ssrl_tools: {preset: ssrl_tools}
