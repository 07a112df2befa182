"""Behaviour-cloning warm start of ppo.py (optional, off by default): the DLS
baseline (fsw/gnc/dls_guidance, issue 3) as the expert, DAgger style. The
shipped policy does not use it; ppo-bc-s1 did (policy/train/train_bc.sh).
"""

import csv
import os
import shutil
import time

import numpy as np
import torch


def behaviour_cloning(trainer, ep_writer):
    """DAgger of the DLS expert through the trainer's rollout worker (--bc-iters K > 0):
    iteration 0 steps with the expert, later ones with the actor mean; every observation
    is labelled with the expert's action and the actor mean fitted by MSE. Checkpointed
    per iteration; the warm start alone is kept as checkpoint_bc.pt."""
    a = trainer.args
    data_o, data_a = trainer.bc_data
    new = trainer.bc_iter == 0
    bc_log = open(os.path.join(a.out, "bc.csv"), "w" if new else "a", newline="")
    w = csv.writer(bc_log)
    if new:
        w.writerow(["iter", "samples", "mse", "mean_abs_err", "episodes_success", "wall_s"])
    opt = torch.optim.Adam(trainer.actor.parameters(), lr=a.bc_lr)
    for k in range(trainer.bc_iter, a.bc_iters):
        # Fresh episodes each iteration, so every iteration sees the approach phase.
        trainer.worker.start("expert", trainer.actor, trainer.norm, steps=a.bc_steps, use_expert=k == 0,
                          reset_seed=a.seed * 1_000_003 + 500_000 + k)
        batch, timers = trainer.worker.wait()
        trainer.timer.add("env", timers["env"])
        trainer.timer.add("policy", timers["policy"])
        trainer.log_episodes(batch["ends"], trainer.bc_steps, ep_writer, "bc%d" % k)
        trainer.bc_steps += a.bc_steps * a.n_envs
        succ = [e[5] for e in batch["ends"]]
        data_o.append(batch["obs"].reshape(-1, batch["obs"].shape[-1]))
        data_a.append(batch["expert"].reshape(-1, batch["expert"].shape[-1]))
        if k == 0:
            trainer.norm.update(data_o[0])
            trainer.norm.freeze()
        tb = time.time()
        X = trainer.norm(torch.from_numpy(np.concatenate(data_o)))
        Y = torch.from_numpy(np.concatenate(data_a))
        mse = 0.0
        for u in range(a.bc_updates):
            idx = torch.randint(0, X.shape[0], (a.bc_batch,), generator=trainer.gen)
            loss = ((trainer.actor(X[idx])[0] - Y[idx]) ** 2).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            mse = 0.98 * mse + 0.02 * loss.item() if u else loss.item()
        with torch.no_grad():
            err = (trainer.actor(X[-20000:])[0] - Y[-20000:]).abs().mean().item()
        trainer.timer.add("bc", time.time() - tb)
        w.writerow([k, X.shape[0], mse, err, "%d/%d" % (sum(succ), len(succ)), trainer.wall()])
        bc_log.flush()
        trainer.bc_iter = k + 1
        trainer.bc_data = (data_o, data_a)
        trainer.save()
    bc_log.close()
    trainer.actor.set_std(a.bc_std)
    trainer.bc_done = True
    trainer.save()
    # The warm start alone, kept for comparison with the PPO-tuned actor.
    shutil.copy(os.path.join(a.out, "checkpoint.pt"), os.path.join(a.out, "checkpoint_bc.pt"))
