#!/usr/bin/python3
"""Writes the model card (.md) of a shipped policy image from the files the
project's own commands produced: the training run folder (config.json,
summary.json, bc.csv, progress.csv), the image (syncarm image inspect) and
the `syncarm mc` evaluation folders. Nothing in the card is typed by hand.

    /usr/bin/python3 policy/export/model_card.py --run RUN --image IMG \
        --command "exact training command" [--eval DIR ...] [--baseline DIR ...] --out CARD.md
"""
import argparse
import csv
import hashlib
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "train"))
import envs  # noqa: E402  (the env module's sizes)
from nets import HIDDEN  # noqa: E402

PAPER = {"nominal": "100 % (5 cm / 5 deg / 30 s), first entry mean 103 s, max 219 s",
         "spin-error": "94 %", "large-target": "100 % up to 64.5 cm goal radius",
         "mismatch": "(ours, not in the paper)"}


PAPER_CURVE = ("The paper's Figure 4 (\"Average episode reward throughout training\") spans 3,500 episodes of "
               "420 s, 4.9 M timesteps, of PPO from scratch with the same network and hyperparameters; our text of "
               "the paper carries the caption and these totals, not the curve's values, so the comparison is by "
               "totals: where our curve reaches the DLS line, and after how many steps.\n")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fmt(x, nd=3):
    if x is None:  # summary.json writes an infinite threshold (no qualifying window) as null
        return "inf"
    return ("%." + str(nd) + "g") % x


def mc_files(d):
    """A `syncarm mc` output folder, or a docs/results prefix (PREFIX_episodes.csv, PREFIX_summary.json)."""
    if os.path.isdir(d) and os.path.exists(os.path.join(d, "summary.json")):
        return os.path.join(d, "summary.json"), os.path.join(d, "episodes.csv")
    return d + "_summary.json", d + "_episodes.csv"


def eval_line(d):
    sp, ep_path = mc_files(d)
    s = json.load(open(sp))
    ep = rows(ep_path)
    n = len(ep)
    succ = sum(int(r["success"]) for r in ep)
    fe = [float(r["first_entry_s"]) for r in ep if float(r["first_entry_s"]) >= 0]
    li = [float(r["longest_inside_s"]) for r in ep]
    t30 = s.get("tightest_thresholds_100pct", {}).get("30s", {})
    th = s.get("thresholds", {})
    gate = "%g cm / %g deg / %g s" % (100 * th.get("position_m", float("nan")), th.get("theta_deg", float("nan")),
                                      th.get("hold_s", float("nan")))
    contacts = sum(int(r.get("terminated_collision", 0)) for r in ep)  # absent before the collision truth
    line = "| %s | %s | %d | %.1f %% (%d/%d) | %s | %s / %s | %.1f | %s m | %s deg | %d | %d |" % (
        s.get("guidance", "?"), s["campaign"], n, 100.0 * succ / max(n, 1), succ, n, gate,
        fmt(sum(fe) / len(fe)) if fe else "-", fmt(max(fe)) if fe else "-", sum(li) / max(n, 1),
        fmt(t30.get("position_m", float("nan"))), fmt(t30.get("theta_deg", float("nan"))),
        sum(int(r["terminated_singular"]) for r in ep), contacts)
    extra = ""
    if s["campaign"] == "large-target":
        fails = [((float(r["grasp_x_m"]) ** 2 + float(r["grasp_y_m"]) ** 2) ** 0.5) for r in ep
                 if not int(r["success"])]
        extra = ("smallest goal radius of a failed episode: %.3f m" % min(fails)) if fails else \
            "no failed episode (largest goal radius tried: %.3f m)" % max(
                (float(r["grasp_x_m"]) ** 2 + float(r["grasp_y_m"]) ** 2) ** 0.5 for r in ep)
    two = sum(1 for r in ep if float(r["tight_pos_m_hold30"]) < 0.02 and float(r["tight_theta_deg_hold30"]) < 2.0)
    return line, extra, s, ("%d/%d episodes hold < 2 cm and < 2 deg for 30 s (each gate with the other at 5 cm / 5 deg)"
                            "%s" % (two, n, "; a contact later in an episode still fails it" if contacts else ""))


def parse_args():
    p = argparse.ArgumentParser()
    p.add_argument("--run", required=True)
    p.add_argument("--image", required=True)
    p.add_argument("--command", required=True, help="the exact training command")
    p.add_argument("--export-command", default="")
    p.add_argument("--eval", nargs="*", default=[])
    p.add_argument("--eval-commands", nargs="*", default=[])
    p.add_argument("--baseline", nargs="*", default=[])
    p.add_argument("--build-dir", required=True)
    p.add_argument("--notes", default="", help="a file of extra Markdown (findings) to append")
    p.add_argument("--config-note", default="", help="a remark on config.json (e.g. from a finalizing call)")
    p.add_argument("--out", required=True)
    return p.parse_args()


def load_run(run):
    """The training run's own files: its arguments, summary, PPO curve and BC log (absent without BC)."""
    cfg = json.load(open(os.path.join(run, "config.json")))["args"]
    summ = json.load(open(os.path.join(run, "summary.json")))
    prog = rows(os.path.join(run, "progress.csv"))
    bc = rows(os.path.join(run, "bc.csv")) if os.path.exists(os.path.join(run, "bc.csv")) else []
    return cfg, summ, prog, bc


def image_section(a, name):
    """Title, the image as `syncarm image inspect` prints it, and the commands that made it."""
    inspect = subprocess.run([os.path.join(a.build_dir, "bin", "syncarm-image"), "inspect", a.image],
                             capture_output=True, text=True).stdout
    sha = hashlib.sha256(open(a.image, "rb").read()).hexdigest()
    L = ["# Model card: `%s`\n" % name]
    L.append("Guidance policy for SPEC §6 (paper Table 2 network), trained on our own simulator "
             "(`syncarm_env`, the `sim/mc` closed loop) and exported to a signed flight image. "
             "Generated by `policy/export/model_card.py` from the run's own files.\n")
    L.append("## Image\n```\n%s```\nsha256 `%s`. Signed with the **test key** `tests/data/keys/policy_test.sec` "
             "(key id above); verify with `syncarm image verify --public tests/data/keys/policy_test.pub`.\n" % (inspect, sha))
    L.append("## How it was trained\n```\n%s\n```\n" % a.command)
    if a.export_command:
        L.append("Export:\n```\n%s\n```\n" % a.export_command)
    return L


def warm_start_line(cfg):
    """Says whether the run began with behaviour cloning and, if so, how."""
    warm = cfg["bc_iters"] > 0
    return "**Warm start: %s.** %s\n" % (
        "yes — behaviour cloning of the DLS baseline (DAgger), then PPO" if warm else "no — pure PPO",
        ("%d DAgger iterations: iteration 0 rolls out the DLS expert (`fsw/gnc/dls_guidance`, issue 3), "
         "later ones the actor's mean; every visited observation is labelled with the expert's command; "
         "the actor mean is fitted by MSE (Adam, lr %g, batch %d, %d steps per iteration). Then the std is set "
         "to %g, the critic is trained alone for %d PPO iterations, then PPO updates both." % (
             cfg["bc_iters"], cfg["bc_lr"], cfg["bc_batch"], cfg["bc_updates"], cfg["bc_std"],
             cfg["critic_warmup_iters"])) if warm else "")


def training_table(cfg, summ):
    """Steps, episodes and where the wall time went (summary.json)."""
    t = summ["timers_s"]
    L = ["| quantity | value |\n| --- | --- |"]
    L.append("| seed | %d |" % cfg["seed"])
    L.append("| training campaign | %s |" % cfg["campaign"])
    L.append("| PPO env steps | %d (%d iterations) |" % (summ["ppo_steps"], summ["iterations"]))
    L.append("| behaviour-cloning env steps | %d |" % summ["bc_steps"])
    L.append("| training episodes finished | %d |" % summ["episodes"])
    L.append("| wall time | %.0f s (%.2f h) on this 2-core machine, shared with other jobs |" % (summ["wall_s"], summ["wall_s"] / 3600))
    overlap = summ.get("overlap", False)
    L.append("| time split | env %.0f s, policy inference %.0f s%s, PPO updates %.0f s, BC fitting %.0f s%s |" % (
        t["env"], t["policy"], " (both in the rollout process, during the updates)" if overlap else "",
        t["update"], t["bc"], (", waiting for rollouts %.0f s" % t["wait"]) if "wait" in t else ""))
    if "update_ms_per_minibatch" in summ:
        L.append("| PPO update | %.1f ms per minibatch of %d (all epochs) |" % (summ["update_ms_per_minibatch"],
                                                                         cfg["minibatch"]))
    L.append("| update time share | %.1f %% (PPO updates / wall) ; BC fitting %.1f %% |" % (
        100 * t["update"] / summ["wall_s"], 100 * t["bc"] / summ["wall_s"]))
    L.append("| env steps/s | %.0f in the env alone; %.0f overall (all env steps / wall) |" % (
        summ["env_steps_per_s_env_only"], summ["env_steps_per_s_overall"]))
    return L


def network_line(obs_dim, act_dim):
    """The layer sizes of policy/train/nets.py, with the env module's observation and action sizes."""
    hidden = "-".join(str(h) for h in HIDDEN)
    return ("actor %d-%s-%d tanh, identity output (0-%d mean, %d-%d std via softplus + 1e-3), critic %d-%s-1 tanh"
            % (obs_dim, hidden, 2 * act_dim, act_dim - 1, act_dim, 2 * act_dim - 1, obs_dim, hidden))


def hyperparameter_table(cfg, config_note, network):
    """Every argument of the training call, each marked with where its value comes from."""
    L = ["\nEvery hyperparameter (the command line's full argument set, `config.json`)%s:\n" % (
        (" — " + config_note) if config_note else "")]
    L.append("| parameter | value | source |\n| --- | --- | --- |")
    paper = {"clip": 0.2, "gamma": 0.99, "ent_coef": 0.01, "minibatch": 128, "epochs": 4}
    for k in sorted(cfg):
        if k in paper:
            src = "paper §4" if cfg[k] == paper[k] else "ours (paper §4: %g)" % paper[k]
        elif k == "lr_actor":
            src = "paper Table 2" if cfg[k] == 1e-5 else "ours (paper Table 2: 1e-5)"
        else:
            src = "ours"
        L.append("| `%s` | %s | %s |" % (k, cfg[k], src))
    L.append("\nFixed in code (`policy/train/nets.py`): " + network + "; Adam eps 1e-5; "
             "observation normalizer: Welford statistics over the first data (the expert's iteration with "
             "BC, else `norm_warmup` steps), then frozen, std floor 1e-3; advantages normalized per minibatch; "
             "time-limit truncation bootstrapped with V(final observation); actions clipped to [-1, 1] "
             "by the env (as the flight engine).\n")
    return L


def learning_section(bc, prog, name):
    """The BC iterations (bc.csv) and the last PPO iteration (progress.csv), where the run has them."""
    L = []
    if bc:
        L.append("Behaviour-cloning iterations (`bc.csv`):\n\n| iter | samples | final MSE | mean abs err (last 20k) | wall s |\n| --- | --- | --- | --- | --- |")
        for r in bc:
            L.append("| %s | %s | %.3g | %.3g | %.0f |" % (r["iter"], r["samples"], float(r["mse"]),
                                                       float(r["mean_abs_err"]), float(r["wall_s"])))
    if prog:
        last = prog[-1]
        L.append("\n![learning curve](%s)\n" % name.replace(".img", ".reward.png"))
        L.append(PAPER_CURVE)
        L.append("\nLast PPO iteration: mean return of the last 64 training episodes %.2f, their success "
                 "rate %.2f, approx KL %.3g, clip fraction %.3g, mean std %.3g. Curve: `%s` (paper Figure 4).\n" % (
                     float(last["mean_return_64"]), float(last["success_rate_64"]), float(last["approx_kl"]),
                     float(last["clipfrac"]), float(last["std_mean"]), name.replace(".img", ".reward.png")))
    return L


def evaluation_section(a, name):
    """One table row per `syncarm mc` folder (policy first, then baselines), their remarks below it."""
    L = ["## Evaluation with the flight engine\n"]
    L.append("`syncarm mc --guidance policy --image %s` (the fsw/nn engine in the `sim/mc` loop); "
             "DLS baseline (issue 3) beside it.\n" % name)
    L.append("| guidance | campaign | episodes | success | success gate | first entry mean / max [s] | longest inside mean [s] | tightest 100 % pos (hold 30 s) | tightest 100 % theta | singular stops | contacts |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    extras = []
    for d in a.eval + a.baseline:
        line, extra, s, two = eval_line(d)
        L.append(line)
        if extra:
            extras.append("- %s / %s: %s" % (s.get("guidance"), s["campaign"], extra))
        extras.append("- %s / %s: %s" % (s.get("guidance"), s["campaign"], two))
    L.append("")
    L += extras
    return L


def closing_section(a):
    """The paper's figures to compare with, the evaluation commands and any hand-written findings."""
    L = ["\nPaper (floor): " + "; ".join("%s %s" % (k, v) for k, v in PAPER.items()) + ".\n"]
    if a.eval_commands:
        L.append("Commands:\n```\n" + "\n".join(a.eval_commands) + "\n```\n")
    if a.notes and os.path.exists(a.notes):
        L.append(open(a.notes).read())
    return L


def main():
    a = parse_args()
    cfg, summ, prog, bc = load_run(a.run)
    name = os.path.basename(a.image)
    L = image_section(a, name)
    L.append(warm_start_line(cfg))
    L += training_table(cfg, summ)
    se = envs.import_env(a.build_dir)
    L += hyperparameter_table(cfg, a.config_note, network_line(se.OBS_DIM, se.ACT_DIM))
    L += learning_section(bc, prog, name)
    L += evaluation_section(a, name)
    L += closing_section(a)
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")
    print(a.out)


if __name__ == "__main__":
    main()
