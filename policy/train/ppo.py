#!/usr/bin/python3
"""PPO training of the guidance policy (paper §3-§4, SPEC §6, issue 6).

    /usr/bin/python3 policy/train/ppo.py --out out/train/run1 --seed 1 \
        --total-steps 2000000 [--bc-iters 6] [--resume]

Environment: syncarm_env.BatchEnv (sim/python), the sim/mc closed loop.
Actions are normalized joint rates, clipped to [-1, 1] and scaled by
3 deg/s inside the env, as the flight engine does with the mean.

Optional warm start (--bc-iters K > 0): DAgger-style behaviour cloning of
the DLS baseline (fsw/gnc/dls_guidance, issue 3): iteration 0 rolls out the
expert, iterations 1..K-1 roll out the current actor mean, every visited
observation is labelled with the expert's command, and the actor mean is
fitted (MSE) to the aggregate. Then the critic is fitted with the actor
frozen, then PPO proper. Off by default; the model card says if it was used.

Outputs in --out: config.json, progress.csv (one row per PPO iteration),
episodes.csv (every finished training episode), bc.csv, checkpoint.pt
(latest, resumable), reward.png (paper Figure 4).
"""

import csv
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import envs  # noqa: E402  (sets threads and malloc before torch loads)
import blas  # noqa: E402

import numpy as np  # noqa: E402
import torch  # noqa: E402

from nets import Actor, Critic, ObsNorm  # noqa: E402
import ppo_args  # noqa: E402
from run_log import open_logs, progress, write_config  # noqa: E402

torch.set_num_threads(1)


def parse(argv=None):
    # The options live in ppo_args.py; the help text stays this file's docstring.
    return ppo_args.parse(argv, __doc__)


class Timer:
    def __init__(self):
        self.t = {"env": 0.0, "policy": 0.0, "update": 0.0, "bc": 0.0}

    def add(self, k, dt):
        self.t[k] += dt


class Trainer:
    def __init__(self, args):
        self.args = args
        os.makedirs(args.out, exist_ok=True)
        self.se = envs.import_env(args.build_dir)
        torch.manual_seed(args.seed)
        self.gen = torch.Generator().manual_seed(args.seed)
        self.rng = np.random.default_rng(args.seed)
        self.env = self.se.BatchEnv(args.config, args.campaign, args.n_envs, args.env_threads, 1)
        self.actor = Actor(args.init_std)
        self.critic = Critic()
        self.norm = ObsNorm()
        self.opt = torch.optim.Adam([
            {"params": self.actor.parameters(), "lr": args.lr_actor},
            {"params": self.critic.parameters(), "lr": args.lr_critic},
        ], eps=1e-5)
        self.iteration = 0
        self.steps = 0          # PPO env steps
        self.bc_steps = 0       # env steps spent in behaviour cloning
        self.bc_done = False
        self.bc_iter = 0        # BC iterations completed
        self.bc_data = ([], [])  # aggregate (observations, expert actions)
        self.episodes = 0
        self.wall_before = 0.0  # wall time of earlier sessions (resume)
        self.timer = Timer()
        self.t0 = time.time()
        self.recent = []        # (return, success) of recent training episodes

    # ---- persistence -------------------------------------------------------
    def save(self):
        ck = {
            "actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
            "opt": self.opt.state_dict(), "norm": self.norm.state_dict(),
            "iteration": self.iteration, "steps": self.steps, "bc_steps": self.bc_steps,
            "bc_done": self.bc_done, "episodes": self.episodes, "bc_iter": self.bc_iter,
            "bc_data": self.bc_data if not self.bc_done else ([], []),
            "wall": self.wall(), "timer": self.timer.t, "gen": self.gen.get_state(),
            "torch_rng": torch.get_rng_state(), "np_rng": self.rng.bit_generator.state,
            "args": vars(self.args),
        }
        tmp = os.path.join(self.args.out, "checkpoint.pt.tmp")
        torch.save(ck, tmp)
        os.replace(tmp, os.path.join(self.args.out, "checkpoint.pt"))

    def load(self):
        ck = torch.load(os.path.join(self.args.out, "checkpoint.pt"))
        self.actor.load_state_dict(ck["actor"])
        self.critic.load_state_dict(ck["critic"])
        self.opt.load_state_dict(ck["opt"])
        for g, lr in zip(self.opt.param_groups, (self.args.lr_actor, self.args.lr_critic)):
            g["lr"] = lr
        self.norm.load_state_dict(ck["norm"])
        self.iteration, self.steps = ck["iteration"], ck["steps"]
        self.bc_steps, self.bc_done, self.episodes = ck["bc_steps"], ck["bc_done"], ck["episodes"]
        self.bc_iter, self.bc_data = ck.get("bc_iter", 0), ck.get("bc_data", ([], []))
        self.wall_before = ck["wall"]
        self.timer.t = ck["timer"]
        self.gen.set_state(ck["gen"])
        torch.set_rng_state(ck["torch_rng"])
        self.rng.bit_generator.state = ck["np_rng"]

    def wall(self):
        return self.wall_before + time.time() - self.t0

    def env_seed(self):
        # A resumed run restarts its episodes from a seed of (seed, iteration).
        return self.args.seed * 1_000_003 + self.iteration

    # ---- stepping ----------------------------------------------------------
    def env_step(self, act):
        t = time.time()
        out = self.env.step(np.ascontiguousarray(act, dtype=np.float32))
        self.timer.add("env", time.time() - t)
        return out

    def log_episodes(self, info, done, writer, phase):
        for i in np.nonzero(done)[0]:
            self.episodes += 1
            row = [phase, self.episodes, self.steps + self.bc_steps, int(info["episode_index"][i]),
                   float(info["episode_return"][i]), int(info["episode_length"][i]),
                   int(info["episode_success"][i]), float(info["episode_first_entry"][i]),
                   float(info["episode_longest_inside"][i])]
            writer.writerow(row)
            if phase == "ppo":
                self.recent.append((row[4], row[6]))
                self.recent = self.recent[-64:]

    # ---- behaviour cloning warm start -------------------------------------
    def behaviour_cloning(self, ep_writer):
        a = self.args
        data_o, data_a = self.bc_data
        new = self.bc_iter == 0
        bc_log = open(os.path.join(a.out, "bc.csv"), "w" if new else "a", newline="")
        w = csv.writer(bc_log)
        if new:
            w.writerow(["iter", "samples", "mse", "mean_abs_err", "episodes_success", "wall_s"])
        opt = torch.optim.Adam(self.actor.parameters(), lr=a.bc_lr)
        for k in range(self.bc_iter, a.bc_iters):
            # Fresh episodes each iteration, so every iteration sees the approach phase.
            obs, _ = self.env.reset(a.seed * 1_000_003 + 500_000 + k)
            succ = []
            for t in range(a.bc_steps):
                expert = self.env.expert_actions()
                data_o.append(obs.copy())
                data_a.append(expert)
                if k == 0:
                    act = expert
                else:
                    tp = time.time()
                    with torch.no_grad():
                        act = self.actor(self.norm(obs))[0].numpy()
                    self.timer.add("policy", time.time() - tp)
                obs, _, te, tr, info = self.env_step(act)
                self.bc_steps += a.n_envs
                done = te | tr
                self.log_episodes(info, done, ep_writer, "bc%d" % k)
                succ += [bool(info["episode_success"][i]) for i in np.nonzero(done)[0]]
                progress(a.quiet, "BC %d/%d  step %d/%d  samples %d  wall %.0f s" % (
                    k + 1, a.bc_iters, t + 1, a.bc_steps, len(data_o) * a.n_envs, self.wall()))
            if k == 0:
                for o in data_o:
                    self.norm.update(o)
                self.norm.freeze()
            tb = time.time()
            X = self.norm(torch.from_numpy(np.concatenate(data_o)))
            Y = torch.from_numpy(np.concatenate(data_a))
            mse = 0.0
            for u in range(a.bc_updates):
                idx = torch.randint(0, X.shape[0], (a.bc_batch,), generator=self.gen)
                loss = ((self.actor(X[idx])[0] - Y[idx]) ** 2).mean()
                opt.zero_grad()
                loss.backward()
                opt.step()
                mse = 0.98 * mse + 0.02 * loss.item() if u else loss.item()
            with torch.no_grad():
                err = (self.actor(X[-20000:])[0] - Y[-20000:]).abs().mean().item()
            self.timer.add("bc", time.time() - tb)
            w.writerow([k, X.shape[0], mse, err, "%d/%d" % (sum(succ), len(succ)), self.wall()])
            bc_log.flush()
            self.bc_iter = k + 1
            self.bc_data = (data_o, data_a)
            self.save()
        bc_log.close()
        self.actor.set_std(a.bc_std)
        self.bc_done = True

    # ---- PPO ---------------------------------------------------------------
    def rollout(self, obs, ep_writer):
        a, n, T = self.args, self.args.n_envs, self.args.rollout
        O = torch.zeros(T, n, 32)
        A = torch.zeros(T, n, 7)
        LP = torch.zeros(T, n)
        V = torch.zeros(T, n)
        R = torch.zeros(T, n)
        D = torch.zeros(T, n)
        for t in range(T):
            if not self.norm.frozen:
                self.norm.update(obs)
                if self.steps >= a.norm_warmup:
                    self.norm.freeze()
            tp = time.time()
            x = self.norm(torch.from_numpy(obs.copy()))
            with torch.no_grad():
                mean, std = self.actor(x)
                act = mean + std * torch.randn(mean.shape, generator=self.gen)
                logp = torch.distributions.Normal(mean, std).log_prob(act).sum(-1)
                v = self.critic(x)
            self.timer.add("policy", time.time() - tp)
            obs, rew, te, tr, info = self.env_step(act.numpy())
            r = torch.from_numpy(rew.copy()) * a.reward_scale
            if tr.any():  # time limit: bootstrap from the value of the final observation
                tp = time.time()
                fo = self.norm(torch.from_numpy(info["final_observation"][tr].copy()))
                with torch.no_grad():
                    r[torch.from_numpy(tr)] += a.gamma * self.critic(fo)
                self.timer.add("policy", time.time() - tp)
            O[t], A[t], LP[t], V[t], R[t] = x, act, logp, v, r
            D[t] = torch.from_numpy((te | tr).astype(np.float32))
            self.steps += n
            self.log_episodes(info, te | tr, ep_writer, "ppo")
        with torch.no_grad():
            last_v = self.critic(self.norm(torch.from_numpy(obs.copy())))
        adv = torch.zeros(T, n)
        gae = torch.zeros(n)
        for t in reversed(range(T)):
            nv = last_v if t == T - 1 else V[t + 1]
            nonterm = 1.0 - D[t]
            delta = R[t] + a.gamma * nv * nonterm - V[t]
            gae = delta + a.gamma * a.gae_lambda * nonterm * gae
            adv[t] = gae
        ret = adv + V
        return obs, (O.reshape(T * n, 32), A.reshape(T * n, 7), LP.reshape(-1), adv.reshape(-1),
                     ret.reshape(-1), V.reshape(-1))

    def update(self, batch, critic_only):
        a = self.args
        O, A, LP, ADV, RET, _ = batch
        N = O.shape[0]
        stats = {"pg": 0.0, "vf": 0.0, "ent": 0.0, "kl": 0.0, "clipfrac": 0.0}
        count = 0
        t = time.time()
        for _ in range(a.epochs):
            perm = torch.randperm(N, generator=self.gen)
            for s in range(0, N - a.minibatch + 1, a.minibatch):
                idx = perm[s:s + a.minibatch]
                v = self.critic(O[idx])
                vf = 0.5 * ((v - RET[idx]) ** 2).mean()
                if critic_only:
                    loss = a.vf_coef * vf
                    pg = ent = kl = cf = torch.zeros(())
                else:
                    mean, std = self.actor(O[idx])
                    dist = torch.distributions.Normal(mean, std)
                    lp = dist.log_prob(A[idx]).sum(-1)
                    ratio = torch.exp(lp - LP[idx])
                    adv = ADV[idx]
                    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
                    pg = -torch.min(ratio * adv, ratio.clamp(1 - a.clip, 1 + a.clip) * adv).mean()
                    ent = dist.entropy().sum(-1).mean()
                    loss = pg - a.ent_coef * ent + a.vf_coef * vf
                    with torch.no_grad():
                        kl = (LP[idx] - lp).mean()
                        cf = ((ratio - 1).abs() > a.clip).float().mean()
                self.opt.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(list(self.actor.parameters()) + list(self.critic.parameters()),
                                               a.max_grad_norm)
                if critic_only:
                    for p in self.actor.parameters():
                        p.grad = None
                self.opt.step()
                for k, x in zip(stats, (pg, vf, ent, kl, cf)):
                    stats[k] += float(x)
                count += 1
        self.timer.add("update", time.time() - t)
        return {k: v / max(count, 1) for k, v in stats.items()}

    def warm_start(self, ep_writer):
        """Behaviour cloning of the DLS expert, checkpointed (and kept as checkpoint_bc.pt)."""
        self.behaviour_cloning(ep_writer)
        self.save()
        # The warm start alone, kept for comparison with the PPO-tuned actor.
        import shutil
        shutil.copy(os.path.join(self.args.out, "checkpoint.pt"), os.path.join(self.args.out, "checkpoint_bc.pt"))

    def ppo_iteration(self, obs, ep_writer):
        """One rollout and its update: the next observation, the update's statistics, the actor's mean std."""
        obs, batch = self.rollout(obs, ep_writer)
        st = self.update(batch, critic_only=self.iteration < self.args.critic_warmup_iters)
        self.iteration += 1
        with torch.no_grad():
            std_mean = self.actor(batch[0][:256])[1].mean().item()
        return obs, st, std_mean

    def log_iteration(self, pr_writer, st, std_mean):
        """One progress.csv row; returns the recent episodes' mean return and success rate."""
        mr = np.mean([r for r, _ in self.recent]) if self.recent else float("nan")
        sr = np.mean([s for _, s in self.recent]) if self.recent else float("nan")
        tt = self.timer.t
        pr_writer.writerow([self.iteration, self.steps, self.steps + self.bc_steps, self.episodes, mr, sr,
                            st["pg"], st["vf"], st["ent"], st["kl"], st["clipfrac"], std_mean, self.wall(),
                            tt["env"], tt["policy"], tt["update"], tt["bc"]])
        return mr, sr

    def show_progress(self, mr, sr):
        a, tt = self.args, self.timer.t
        fps = self.steps / max(tt["env"] + tt["policy"] + tt["update"], 1e-9)
        frac = min(1.0, self.steps / a.total_steps)
        bar = "#" * int(30 * frac)
        progress(a.quiet, "PPO [%-30s] %d/%d steps  it %d  R64 %.2f  succ %.2f  %.0f steps/s  wall %.0f s" % (
            bar, self.steps, a.total_steps, self.iteration, mr, sr, fps, self.wall()))

    def write_summary(self):
        """summary.json: steps, episodes and where the wall time went; also returned."""
        tt = self.timer.t
        summary = {"ppo_steps": self.steps, "bc_steps": self.bc_steps, "iterations": self.iteration,
                   "episodes": self.episodes, "wall_s": self.wall(), "timers_s": tt,
                   "update_share": tt["update"] / max(self.wall(), 1e-9),
                   "env_steps_per_s_env_only": (self.steps + self.bc_steps) / max(tt["env"], 1e-9),
                   "env_steps_per_s_overall": (self.steps + self.bc_steps) / max(self.wall(), 1e-9)}
        with open(os.path.join(self.args.out, "summary.json"), "w") as f:
            json.dump(summary, f, indent=2)
        return summary

    def run(self):
        a = self.args
        resumed = a.resume and os.path.exists(os.path.join(a.out, "checkpoint.pt"))
        if resumed:
            self.load()
        write_config(a, resumed)
        (epf, epw), (prf, prw) = open_logs(a.out, "a" if resumed else "w")
        if a.bc_iters > 0 and not self.bc_done:
            self.warm_start(epw)
        obs, _ = self.env.reset(self.env_seed())
        while self.steps < a.total_steps:
            if a.time_limit_s and self.wall() > a.time_limit_s:
                break
            obs, st, std_mean = self.ppo_iteration(obs, epw)
            mr, sr = self.log_iteration(prw, st, std_mean)
            prf.flush()
            epf.flush()
            self.show_progress(mr, sr)
            if self.iteration % a.checkpoint_every == 0:
                self.save()
        self.save()
        epf.close()
        prf.close()
        if not a.quiet:
            sys.stderr.write("\n")
        summary = self.write_summary()
        try:
            import plot_curve
            plot_curve.plot(a.out)
        except Exception as e:  # plotting is not training: report, keep the run
            sys.stderr.write("plot failed: %s\n" % e)
        return summary


def main(argv=None):
    args = parse(argv)
    print("ppo: BLAS " + ", ".join(blas.require_fast_blas()), file=sys.stderr)
    s = Trainer(args).run()
    print(json.dumps(s, indent=2))


if __name__ == "__main__":
    main()
