"""A short TD3 in PyTorch on serl's environment: the Python API in use, not serl's trainer.

    PYTHONPATH=build/python python3 apps/python/examples/train_td3_torch.py --episodes 50

Needs Debian's python3-torch. Plain TD3 (Fujimoto et al. 2018) with Gaussian exploration and a
uniform replay buffer; serl's own `serl train --preset ours` adds the Difficulty Manager and
Episodic Noise and is far faster. Not run by the tests.
"""

import argparse
import copy

import numpy as np
import torch
from torch import nn

import serl


def mlp(n_in, n_out, hidden=256, tanh=False):
    layers = [nn.Linear(n_in, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(),
              nn.Linear(hidden, n_out)]
    return nn.Sequential(*(layers + [nn.Tanh()] if tanh else layers))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--sim", default="kinematic")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)

    env = serl.PoseRegulationEnv(sim=args.sim)
    n_obs, n_act = env.observation_space.shape[0], env.action_space.shape[0]
    actor = mlp(n_obs, n_act, tanh=True)
    critics = nn.ModuleList([mlp(n_obs + n_act, 1), mlp(n_obs + n_act, 1)])
    actor_target, critics_target = copy.deepcopy(actor), copy.deepcopy(critics)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-3)
    critic_opt = torch.optim.Adam(critics.parameters(), lr=1e-3)
    gamma, tau, batch, delay = 0.95, 0.005, 256, 2

    capacity = 50_000
    buf = {k: np.zeros((capacity, n), np.float32)
           for k, n in [("s", n_obs), ("a", n_act), ("r", 1), ("s2", n_obs), ("done", 1)]}
    size, updates = 0, 0
    for episode in range(args.episodes):
        obs, info = env.reset(seed=args.seed * 100_000 + episode)
        ret, terminated, truncated = 0.0, False, False
        while not (terminated or truncated):
            with torch.no_grad():
                action = actor(torch.as_tensor(obs)).numpy()
            action = np.clip(action + rng.normal(0.0, 0.2, n_act), -1.0, 1.0)
            obs2, reward, terminated, truncated, info = env.step(action)
            i = size % capacity
            for key, value in [("s", obs), ("a", action), ("r", reward), ("s2", obs2),
                               ("done", float(terminated))]:
                buf[key][i] = value
            size, obs, ret = size + 1, obs2, ret + reward
            if size < 1000:
                continue
            idx = rng.integers(0, min(size, capacity), batch)
            s, a, r, s2, done = (torch.as_tensor(buf[k][idx]) for k in ("s", "a", "r", "s2", "done"))
            with torch.no_grad():
                noise = (torch.randn_like(a) * 0.2).clamp(-0.5, 0.5)
                a2 = (actor_target(s2) + noise).clamp(-1.0, 1.0)
                q2 = torch.min(*[c(torch.cat([s2, a2], 1)) for c in critics_target])
                target = r + gamma * (1.0 - done) * q2  # only termination stops the bootstrap
            loss = sum(((c(torch.cat([s, a], 1)) - target) ** 2).mean() for c in critics)
            critic_opt.zero_grad()
            loss.backward()
            critic_opt.step()
            updates += 1
            if updates % delay == 0:
                actor_loss = -critics[0](torch.cat([s, actor(s)], 1)).mean()
                actor_opt.zero_grad()
                actor_loss.backward()
                actor_opt.step()
                with torch.no_grad():
                    for net, tgt in [(actor, actor_target), (critics, critics_target)]:
                        for p, pt in zip(net.parameters(), tgt.parameters()):
                            pt.mul_(1 - tau).add_(tau * p)
        print(f"episode {episode:4d}  return {ret:9.2f}  {'S' if terminated else 'F'}  "
              f"final distance {info['distance_m']:.3f} m, {info['angle_rad']:.3f} rad")


if __name__ == "__main__":
    main()
