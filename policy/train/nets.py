"""Actor, critic and the observation normalizer of the guidance policy.

Table 2 of the paper: actor 32-300-300-300-14 tanh (outputs 0-6 the mean of
the normalized joint-rate command, 7-13 its standard deviation), critic
32-300-300-300-1 tanh. The last layers are linear (identity), as the flight
image declares them. The std head goes through softplus (+ a floor) so any
raw output gives a valid std; the flight engine never reads it (SPEC §6).

The observation and action sizes are the env module's (syncarm_env.OBS_DIM,
ACT_DIM, from sim/python/module.cpp): callers pass them, nothing here
writes them again.
"""

import math

import torch
from torch import nn

HIDDEN = (300, 300, 300)
STD_FLOOR = 1e-3


def mlp(sizes):
    """tanh between every pair of layers, identity after the last."""
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            layers.append(nn.Tanh())
    return nn.Sequential(*layers)


def linear_layers(seq):
    """The nn.Linear modules of a Sequential, in order (the image's layers)."""
    return [m for m in seq if isinstance(m, nn.Linear)]


class Actor(nn.Module):
    """pi(a|o): Gaussian with mean = out[:act_dim], std = softplus(out[act_dim:]) + floor.
    obs_dim, act_dim: the env module's OBS_DIM and ACT_DIM."""

    def __init__(self, obs_dim, act_dim, init_std=0.3):
        super().__init__()
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.net = mlp((obs_dim,) + HIDDEN + (2 * act_dim,))
        last = linear_layers(self.net)[-1]
        with torch.no_grad():
            last.weight[:act_dim].mul_(0.01)  # near-zero initial mean (PPO practice)
            last.bias[:act_dim].zero_()
            last.weight[act_dim:].mul_(0.01)
            last.bias[act_dim:].fill_(softplus_inverse(init_std - STD_FLOOR))

    def forward(self, x):
        out = self.net(x)
        mean = out[..., :self.act_dim]
        std = nn.functional.softplus(out[..., self.act_dim:]) + STD_FLOOR
        return mean, std

    def set_std(self, std):
        """Resets the std head to a constant (after behaviour cloning)."""
        last = linear_layers(self.net)[-1]
        with torch.no_grad():
            last.weight[self.act_dim:].zero_()
            last.bias[self.act_dim:].fill_(softplus_inverse(std - STD_FLOOR))


class Critic(nn.Module):
    """V(o); obs_dim: the env module's OBS_DIM."""

    def __init__(self, obs_dim):
        super().__init__()
        self.net = mlp((obs_dim,) + HIDDEN + (1,))

    def forward(self, x):
        return self.net(x).squeeze(-1)


def softplus_inverse(y):
    return y + math.log(-math.expm1(-y))


class ObsNorm:
    """Per-element offset/scale: x = (obs - offset) * scale, as the flight
    engine applies it (the image stores offset and scale). Statistics are
    gathered (Welford, float64) during a warm-up and then frozen, so the
    policy function never shifts under the optimizer and the export is exact.
    dim: the env module's OBS_DIM.
    """

    def __init__(self, dim, min_std=1e-3):
        self.count = 0
        self.mean = torch.zeros(dim, dtype=torch.float64)
        self.m2 = torch.zeros(dim, dtype=torch.float64)
        self.min_std = min_std
        self.frozen = False
        self.offset = torch.zeros(dim)
        self.scale = torch.ones(dim)

    def update(self, x):
        if self.frozen:
            return
        x = torch.as_tensor(x, dtype=torch.float64).reshape(-1, self.mean.numel())
        n = x.shape[0]
        bm = x.mean(0)
        bv = ((x - bm) ** 2).sum(0)
        tot = self.count + n
        delta = bm - self.mean
        self.mean = self.mean + delta * n / tot
        self.m2 = self.m2 + bv + delta ** 2 * self.count * n / tot
        self.count = tot

    def freeze(self):
        std = torch.sqrt(self.m2 / max(self.count - 1, 1)).clamp_min(self.min_std)
        self.offset = self.mean.float()
        self.scale = (1.0 / std).float()
        self.frozen = True

    def __call__(self, obs):
        return (torch.as_tensor(obs) - self.offset) * self.scale

    def state_dict(self):
        return {k: getattr(self, k) for k in ("count", "mean", "m2", "min_std", "frozen", "offset", "scale")}

    def load_state_dict(self, d):
        for k, v in d.items():
            setattr(self, k, v)
