#!/usr/bin/env python3
"""The same TD3 update as td3_update.cpp in PyTorch (one thread, float32): sample a minibatch from
a replay buffer, twin-critic step, delayed actor step with soft target updates (policy delay 2).
With --mode dac, full DAC/UDIL updates: discriminator step (tanh MLP, B + B samples, WGAN-GP
penalty through autograd's double backward), encoder step to fool it (sigmoid-bounded affine map),
rewards recomputed from D for the TD3 minibatch, then the TD3 update.
Timed by the process's CPU time (time.process_time; one thread), the wall time printed too.
Last line: `updates_per_second X` (timed updates / CPU seconds)."""
import argparse
import copy
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


def mlp(sizes, out_act=None):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(nn.ReLU())
    if out_act is not None:
        layers.append(out_act)
    return nn.Sequential(*layers)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hidden", type=int, default=256)
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--updates", type=int, default=1000)
    p.add_argument("--warmup", type=int, default=50)
    p.add_argument("--obs", type=int, default=17)
    p.add_argument("--act", type=int, default=6)
    p.add_argument("--mode", choices=["td3", "dac"], default="td3")
    p.add_argument("--embedding", type=int, default=2)
    a = p.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    h, o, n = a.hidden, a.obs, a.act
    actor = mlp([o, h, h, n], nn.Tanh())
    q1, q2 = mlp([o + n, h, h, 1]), mlp([o + n, h, h, 1])
    actor_t, q1_t, q2_t = copy.deepcopy(actor), copy.deepcopy(q1), copy.deepcopy(q2)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-3)
    critic_opt = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), lr=1e-3)
    size = 10000
    S, A, R, S2 = torch.rand(size, o) * 2 - 1, torch.rand(size, n) * 2 - 1, torch.rand(size, 1), torch.rand(size, o) * 2 - 1
    ND = torch.ones(size, 1)
    gamma, tau, it = 0.99, 0.005, [0]

    d = a.embedding
    enc_raw = nn.Parameter((torch.rand(d, o) * 2 - 1) / o ** 0.5)
    enc_opt = torch.optim.Adam([enc_raw], lr=1e-3)
    disc = nn.Sequential(nn.Linear(2 * d, h), nn.Tanh(), nn.Linear(h, h), nn.Tanh(), nn.Linear(h, 1))
    for m in disc:
        if isinstance(m, nn.Linear):
            nn.init.orthogonal_(m.weight)
            nn.init.zeros_(m.bias)
    disc_opt = torch.optim.Adam(disc.parameters(), lr=1e-3)
    expert = torch.rand(5000, 2 * d) * 2 - 1

    def encode(x):
        return x @ (5.0 * torch.tanh(0.5 * enc_raw)).t()

    def dac_step():
        idx = torch.randint(0, size, (a.batch,))
        learner = torch.cat([encode(S[idx]), encode(S2[idx])], 1)
        xe = expert[torch.randint(0, 5000, (a.batch,))]
        ce = F.binary_cross_entropy_with_logits(disc(xe), torch.ones(a.batch, 1)) + \
            F.binary_cross_entropy_with_logits(disc(learner), torch.zeros(a.batch, 1))
        alpha = torch.rand(a.batch, 1)
        x_hat = (alpha * learner.detach() + (1 - alpha) * xe).requires_grad_(True)
        grad = torch.autograd.grad(disc(x_hat).sum(), x_hat, create_graph=True)[0]
        penalty = 10.0 * ((grad.norm(dim=1) - 1) ** 2).mean()
        disc_opt.zero_grad()
        enc_opt.zero_grad()
        (ce + penalty).backward()
        disc_opt.step()
        enc_raw.grad.neg_()  # the encoder ascends D's loss: it is trained to fool D
        enc_opt.step()

    def update():
        if a.mode == "dac":
            dac_step()
        idx = torch.randint(0, size, (a.batch,))
        s, act, r, s2, nd = S[idx], A[idx], R[idx], S2[idx], ND[idx]
        if a.mode == "dac":
            with torch.no_grad():
                r = disc(torch.cat([encode(s), encode(s2)], 1))
        with torch.no_grad():
            noise = (torch.randn_like(act) * 0.2).clamp(-0.5, 0.5)
            a2 = (actor_t(s2) + noise).clamp(-1, 1)
            sa2 = torch.cat([s2, a2], 1)
            y = r + gamma * nd * torch.min(q1_t(sa2), q2_t(sa2))
        sa = torch.cat([s, act], 1)
        loss = F.mse_loss(q1(sa), y) + F.mse_loss(q2(sa), y)
        critic_opt.zero_grad()
        loss.backward()
        critic_opt.step()
        it[0] += 1
        if it[0] % 2 == 0:
            actor_loss = -q1(torch.cat([s, actor(s)], 1)).mean()
            actor_opt.zero_grad()
            actor_loss.backward()
            actor_opt.step()
            with torch.no_grad():
                for net, tgt in ((actor, actor_t), (q1, q1_t), (q2, q2_t)):
                    for p_, t_ in zip(net.parameters(), tgt.parameters()):
                        t_.mul_(1 - tau).add_(p_, alpha=tau)
        return loss.item()

    for _ in range(a.warmup):
        update()
    start, cpu_start = time.perf_counter(), time.process_time()
    for _ in range(a.updates):
        update()
    cpu, wall = time.process_time() - cpu_start, time.perf_counter() - start
    print(f"pytorch {torch.__version__} {a.mode} update: hidden {h} batch {a.batch} obs {o} act {n}, "
          f"{a.updates} updates in {cpu:.3f} s CPU, {wall:.3f} s wall")
    print(f"updates_per_second {a.updates / cpu:.1f}")


if __name__ == "__main__":
    main()
