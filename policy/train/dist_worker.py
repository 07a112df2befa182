#!/usr/bin/python3
"""One rollout worker of ppo.py --workers K, started by dist_rollout.py (issue 17).

    dist_worker.py W CONFIG_JSON

Worker W (0-based, gloo rank W + 1) makes a BatchEnv of the batch's envs
[W n/K, (W+1) n/K), counts itself in the learner's TCPStore ("ready"), joins the
process group, then answers each broadcast request with its slice of the
rollout (rollout.collect or rollout.expert_rollout) until "stop". It dies
with the learner (PR_SET_PDEATHSIG), and a gloo error or timeout (the
learner gone) ends it with a message and exit code 4.
"""

import ctypes
import datetime
import json
import os
import pickle
import signal
import sys
import time

import envs  # threads and malloc, before torch
import torch
import torch.distributed as dist

from dist_rollout import env_slice, to_bytes, torch_state, worker_seed
from nets import Actor, ObsNorm
from rollout import collect, expert_rollout


def die_with_parent(parent):
    """SIGKILL when the learner dies, so no worker outlives a killed run."""
    try:
        ctypes.CDLL("libc.so.6").prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except OSError:
        pass
    if os.getppid() != parent:
        sys.exit(4)


def receive():
    size = torch.zeros(1, dtype=torch.int64)
    dist.broadcast(size, 0)
    buf = torch.empty(int(size), dtype=torch.uint8)
    dist.broadcast(buf, 0)
    return pickle.loads(buf.numpy().tobytes())


def send(obj):
    buf = to_bytes(obj)
    dist.send(torch.tensor([buf.numel()], dtype=torch.int64), 0)
    dist.send(buf, 0)


class Slice:
    """The worker's envs, actor copy and normalizer copy."""

    def __init__(self, w, cfg):
        k, self.n = cfg["workers"], cfg["n_envs"]
        self.w = w
        self.lo, self.hi = env_slice(self.n, k, w)
        se = envs.import_env(cfg["build_dir"])
        self.env = se.BatchEnv(cfg["config"], cfg["campaign"], self.hi - self.lo, cfg["env_threads"], 1)
        self.env.expert_goal_shift = cfg["bc_expert_goal_shift_m"]
        self.actor, self.norm, self.obs = Actor(se.OBS_DIM, se.ACT_DIM), ObsNorm(se.OBS_DIM), None

    def run(self, req):
        """(batch, timers) of one request; the final observations only where an episode ended."""
        self.actor.load_state_dict(torch_state(req["actor"]))
        self.norm.load_state_dict(torch_state(req["norm"]))
        if req["reset_seed"] is not None:
            self.obs = self.env.reset(worker_seed(req["reset_seed"], self.w))[0].copy()
        c0 = time.process_time()
        if req["kind"] == "rollout":
            self.obs, batch, timers = collect(self.env, self.actor, self.norm, req["steps"], self.obs,
                                              req["noise_seed"], req["warmup_left"], rows=(self.lo, self.hi, self.n))
            batch["final_rows"] = batch.pop("final_obs")[batch["term"] | batch["trunc"]]
        else:
            self.obs, batch, timers = expert_rollout(self.env, self.actor, self.norm, req["steps"], self.obs,
                                                     req["use_expert"])
        timers["cpu"] = time.process_time() - c0
        return batch, timers


def serve(w, cfg):
    torch.set_num_threads(1)
    die_with_parent(cfg["parent"])
    # Twice the learner's: a silent worker is the learner's to name, before its peers give up on it.
    timeout = datetime.timedelta(seconds=2 * cfg["worker_timeout_s"])
    store = dist.TCPStore("127.0.0.1", cfg["port"], None, False, timeout)
    try:
        mine = Slice(w, cfg)
    except (Exception, SystemExit) as e:
        sys.stderr.write("rollout worker %d: cannot make the env: %s\n" % (w, e))
        sys.exit(3)
    store.add("ready", 1)
    try:
        dist.init_process_group("gloo", store=store, rank=w + 1, world_size=cfg["workers"] + 1, timeout=timeout)
        while True:
            req = receive()
            if req["kind"] == "stop":
                break
            try:
                reply = ("ok",) + mine.run(req)
            except Exception as e:  # ground tool: the learner raises it, naming this worker
                reply = ("error", repr(e), None)
            send(reply)
    except RuntimeError as e:  # gloo: the learner is gone or silent past the timeout
        sys.stderr.write("rollout worker %d: lost the learner: %s\n" % (w, e))
        sys.exit(4)
    dist.destroy_process_group()


if __name__ == "__main__":
    serve(int(sys.argv[1]), json.loads(sys.argv[2]))
