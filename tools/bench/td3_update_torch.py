#!/usr/bin/python3
"""The PyTorch peer of bench_td3_update: the same TD3 training step (sfujim/TD3's train(); 256-256 at
batch 256 for Hopper and HalfCheetah, 400-300 at batch 100 with Hopper's dimensions for td3-2018),
timed on one thread. Run by bench_td3_update, which sets the environment for the
"as a user runs it" and "tuned" columns. Prints one JSON object per shape per line."""
import json
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

torch.set_num_threads(1)
torch.manual_seed(0)


class Actor(nn.Module):
    def __init__(self, obs, act, h1, h2):
        super().__init__()
        self.l1, self.l2, self.l3 = nn.Linear(obs, h1), nn.Linear(h1, h2), nn.Linear(h2, act)

    def forward(self, s):
        return torch.tanh(self.l3(F.relu(self.l2(F.relu(self.l1(s))))))


class Critic(nn.Module):
    def __init__(self, obs, act, h1, h2):
        super().__init__()
        self.l1, self.l2, self.l3 = nn.Linear(obs + act, h1), nn.Linear(h1, h2), nn.Linear(h2, 1)
        self.l4, self.l5, self.l6 = nn.Linear(obs + act, h1), nn.Linear(h1, h2), nn.Linear(h2, 1)

    def forward(self, s, a):
        sa = torch.cat([s, a], 1)
        q1 = self.l3(F.relu(self.l2(F.relu(self.l1(sa)))))
        q2 = self.l6(F.relu(self.l5(F.relu(self.l4(sa)))))
        return q1, q2

    def q1(self, s, a):
        sa = torch.cat([s, a], 1)
        return self.l3(F.relu(self.l2(F.relu(self.l1(sa)))))


def bench(name, obs, act, seconds, h1=256, h2=256, batch=256):
    import copy
    gamma, tau, policy_noise, noise_clip = 0.99, 0.005, 0.2, 0.5
    actor, critic = Actor(obs, act, h1, h2), Critic(obs, act, h1, h2)
    actor_t, critic_t = copy.deepcopy(actor), copy.deepcopy(critic)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=3e-4)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=3e-4)
    s, a, r = torch.randn(batch, obs), torch.rand(batch, act) * 2 - 1, torch.randn(batch, 1)
    s2, not_done = torch.randn(batch, obs), torch.ones(batch, 1)
    it = [0]

    def step():
        it[0] += 1
        with torch.no_grad():
            noise = (torch.randn_like(a) * policy_noise).clamp(-noise_clip, noise_clip)
            a2 = (actor_t(s2) + noise).clamp(-1, 1)
            tq1, tq2 = critic_t(s2, a2)
            y = r + not_done * gamma * torch.min(tq1, tq2)
        q1, q2 = critic(s, a)
        loss = F.mse_loss(q1, y) + F.mse_loss(q2, y)
        critic_opt.zero_grad()
        loss.backward()
        critic_opt.step()
        if it[0] % 2 == 0:
            actor_loss = -critic.q1(s, actor(s)).mean()
            actor_opt.zero_grad()
            actor_loss.backward()
            actor_opt.step()
            with torch.no_grad():
                for p, tp in zip(critic.parameters(), critic_t.parameters()):
                    tp.mul_(1 - tau).add_(p, alpha=tau)
                for p, tp in zip(actor.parameters(), actor_t.parameters()):
                    tp.mul_(1 - tau).add_(p, alpha=tau)

    for _ in range(20):
        step()
    # The best of 9 rounds, as bench_td3_update measures its own columns (the least disturbed round).
    best = 0.0
    for _ in range(9):
        n, start = 0, time.perf_counter()
        while n < 4 or time.perf_counter() - start < seconds / 9:
            step()
            n += 1
        best = max(best, n / (time.perf_counter() - start))
    print(json.dumps({"shape": name, "steps_per_s": best}), flush=True)


if __name__ == "__main__":
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 5.0
    bench("Hopper", 11, 3, seconds)
    bench("HalfCheetah", 17, 6, seconds)
    bench("td3-2018", 11, 3, seconds, 400, 300, 100)
