#!/usr/bin/python3
"""PyTorch batch-1 latency of the default policy network (32-300-300-300-14 tanh),
one thread, with the flight pipeline around it (normalize, net, clip, scale).
Prints 'eager <median> <min>' and 'jit <median> <min>': microseconds per
call, median and best of 20 rounds of 500 calls. Called by bench_nn; runs alone too."""
import time

import torch

torch.set_num_threads(1)
torch.manual_seed(0)
net = torch.nn.Sequential(
    torch.nn.Linear(32, 300), torch.nn.Tanh(),
    torch.nn.Linear(300, 300), torch.nn.Tanh(),
    torch.nn.Linear(300, 300), torch.nn.Tanh(),
    torch.nn.Linear(300, 14)).eval().requires_grad_(False)
off, scale, action_scale = torch.zeros(32), torch.ones(32), 3.0 * 3.141592653589793 / 180.0


def policy(obs):
    return (net((obs - off) * scale)[:, :7].clamp(-1.0, 1.0)) * action_scale


def median_us(fn, obs, calls=500, rounds=20):
    with torch.inference_mode():
        for _ in range(200):
            fn(obs)
        t = []
        for _ in range(rounds):
            t0 = time.perf_counter()
            for _ in range(calls):
                fn(obs)
            t.append((time.perf_counter() - t0) / calls * 1e6)
    t.sort()
    return t[len(t) // 2], t[0]


obs = torch.randn(1, 32)
print("eager %.3f %.3f" % median_us(policy, obs))
with torch.inference_mode():
    traced = torch.jit.trace(policy, obs)
print("jit %.3f %.3f" % median_us(traced, obs))
