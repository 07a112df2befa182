#!/usr/bin/python3
"""Exports a trained actor to a signed flight image (SPEC §9, issue 6).

    /usr/bin/python3 policy/export/export.py --checkpoint RUN/checkpoint.pt \
        --key K.sec --out policy/images/NAME.img [--image-version N] [--model-id ID]

Writes, beside --out: NAME.img (signed), NAME.manifest.json + NAME.weights.f32
(the neutral weights manifest of docs/icd/policy-image.md, input of
`syncarm image pack`), and NAME.golden.bin: 1,000 random observations and the
PyTorch actor's mean for each (the FSW engine must reproduce them to 1e-5,
tests/unit/policy). The observation normalization is folded in as the
image's offsets and scales: x = (obs - offset) * scale, exactly the
normalizer the actor was trained with.

golden.bin layout (little-endian): u32 count, u32 obs_dim, u32 mean_dim, then
count*obs_dim float32 observations (raw SI), then count*mean_dim float32 means;
the sizes are the env module's (syncarm_env.OBS_DIM, ACT_DIM, from --build-dir).
"""

import argparse
import glob
import json
import os
import struct
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "train"))
import envs  # noqa: E402,F401  (threads, malloc)

import numpy as np  # noqa: E402
import torch  # noqa: E402

from nets import Actor, ObsNorm, linear_layers  # noqa: E402

torch.set_num_threads(1)


def find_tool(build_dir, name):
    if build_dir:
        return os.path.join(build_dir, "bin", name)
    found = glob.glob(os.path.join(envs.ROOT, "build", "*", "bin", name))
    found.sort(key=os.path.getmtime, reverse=True)
    if not found:
        raise SystemExit("%s not found: build it or pass --build-dir" % name)
    return found[0]


def load(checkpoint, se):
    """The actor and normalizer of a checkpoint, sized by the env module se."""
    ck = torch.load(checkpoint)
    actor = Actor(se.OBS_DIM, se.ACT_DIM)
    actor.load_state_dict(ck["actor"])
    actor.eval()
    norm = ObsNorm(se.OBS_DIM)
    norm.load_state_dict(ck["norm"])
    if not norm.frozen:
        norm.freeze()
    return actor, norm, ck


def golden(actor, norm, count, seed):
    """Random observations spread like the training data: N(0, 1) in the
    normalized space (plus 10 % at 3 sigma), mapped back to raw SI."""
    g = np.random.default_rng(seed)
    z = g.standard_normal((count, actor.obs_dim)).astype(np.float32)
    z[: count // 10] *= 3.0
    obs = (z / norm.scale.numpy() + norm.offset.numpy()).astype(np.float32)
    with torch.no_grad():
        mean = actor(norm(torch.from_numpy(obs)))[0].numpy().astype(np.float32)
    return obs, mean


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--checkpoint", required=True)
    p.add_argument("--key", required=True, help="Ed25519 secret key file (syncarm image keygen)")
    p.add_argument("--out", required=True, help="signed image path (.img)")
    p.add_argument("--image-version", type=int, default=1)
    p.add_argument("--model-id", default=None, help="<= 32 chars; default: the file name")
    p.add_argument("--build-dir", default=None)
    p.add_argument("--golden-count", type=int, default=1000)
    p.add_argument("--golden-seed", type=int, default=12345)
    a = p.parse_args(argv)

    env = envs.import_env(a.build_dir)
    actor, norm, _ = load(a.checkpoint, env)
    # rad/s per unit of clipped mean: 3 deg/s (SPEC §3), the flight table's row (sim/python/module.cpp).
    action_scale = env.ACTION_SCALE
    base = a.out[:-4] if a.out.endswith(".img") else a.out
    name = os.path.basename(base)
    model_id = (a.model_id or name)[:32]
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)

    lin = linear_layers(actor.net)
    tensors = []
    for l in lin:
        tensors += [l.weight, l.bias]
    weights = np.concatenate([t.detach().numpy().ravel() for t in tensors]).astype("<f4")
    weights.tofile(base + ".weights.f32")
    manifest = {
        "format": "syncarm-policy-weights/1",
        "model_id": model_id,
        "image_version": a.image_version,
        "action_scale_rad_s": action_scale,
        "layers": [{"in": l.in_features, "out": l.out_features,
                    "activation": "identity" if i == len(lin) - 1 else "tanh"} for i, l in enumerate(lin)],
        "obs_offset": [float(x) for x in norm.offset.numpy().astype(np.float32)],
        "obs_scale": [float(x) for x in norm.scale.numpy().astype(np.float32)],
        "weights": os.path.basename(base + ".weights.f32"),
    }
    with open(base + ".manifest.json", "w") as f:
        json.dump(manifest, f, indent=1)

    tool = find_tool(a.build_dir, "syncarm-image")
    unsigned = base + ".unsigned"
    subprocess.run([tool, "pack", "--manifest", base + ".manifest.json", "--out", unsigned,
                    "--image-version", str(a.image_version)], check=True)
    subprocess.run([tool, "sign", "--key", a.key, "--in", unsigned, "--out", a.out], check=True)
    os.remove(unsigned)

    obs, mean = golden(actor, norm, a.golden_count, a.golden_seed)
    with open(base + ".golden.bin", "wb") as f:
        f.write(struct.pack("<III", a.golden_count, actor.obs_dim, actor.act_dim))
        f.write(obs.astype("<f4").tobytes())
        f.write(mean.astype("<f4").tobytes())
    print(json.dumps({"image": a.out, "golden": base + ".golden.bin", "model_id": model_id,
                      "params": int(weights.size)}))


if __name__ == "__main__":
    main()
