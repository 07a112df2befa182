#!/usr/bin/python3
"""Faulty policy images for the run-time assurance campaigns (issue 28, "RTA
against faulty policies"), made from a shipped image and signed with the test key:

    faulty_images.py --out DIR [--image policy/images/ppo-s1.img] [--seed 28]

writes DIR/random.img (the same shape and observation normalization, every weight
and bias redrawn as PyTorch's nn.Linear default, U(-1/sqrt(in), 1/sqrt(in)), from a
fixed seed) and DIR/sign-flip.img (the output layer's W and b negated: the command is
the shipped one's negative). Both pass the flight acceptance check: a good signature
says who made an image, not that its network is sane. The third faulty policy, the
shipped network with noise on its output, is `syncarm mc --policy-noise` (no image).
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADER = 128  # docs/icd/policy-image.md: header, then offsets and scales, W_l, b_l, CRC, signature


def read_layers(path, manifest):
    """The image's per-layer (W, b) as float32 arrays (docs/icd/policy-image.md)."""
    b = open(path, "rb").read()
    n0 = manifest["layers"][0]["in"]
    at = HEADER + 8 * n0
    layers = []
    for L in manifest["layers"]:
        w = np.frombuffer(b, "<f4", L["in"] * L["out"], at).reshape(L["out"], L["in"])
        at += 4 * w.size
        bias = np.frombuffer(b, "<f4", L["out"], at)
        at += 4 * bias.size
        layers.append((w.copy(), bias.copy()))
    if at != len(b) - 68:
        raise SystemExit("%s: %d payload bytes left over" % (path, len(b) - 68 - at))
    return layers


def write_image(tool, key, manifest, layers, name, out):
    m = dict(manifest, model_id=name, weights=name + ".weights.f32")
    np.concatenate([a.ravel() for wb in layers for a in wb]).astype("<f4").tofile(
        os.path.join(out, m["weights"]))
    mpath = os.path.join(out, name + ".manifest.json")
    json.dump(m, open(mpath, "w"), indent=1)
    unsigned = os.path.join(out, name + ".unsigned.img")
    subprocess.run([tool, "pack", "--manifest", mpath, "--out", unsigned], check=True)
    subprocess.run([tool, "sign", "--key", key, "--in", unsigned, "--out", os.path.join(out, name + ".img")],
                   check=True)
    os.remove(unsigned)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True)
    p.add_argument("--image", default=os.path.join(ROOT, "policy/images/ppo-s1.img"))
    p.add_argument("--seed", type=int, default=28)
    p.add_argument("--key", default=os.path.join(ROOT, "tests/data/keys/policy_test.sec"))
    a = p.parse_args()
    tool = os.path.join(os.environ.get("SYNCARM_BUILD", os.path.join(ROOT, "build/default")), "bin/syncarm-image")
    manifest = json.load(open(os.path.splitext(a.image)[0] + ".manifest.json"))
    os.makedirs(a.out, exist_ok=True)
    layers = read_layers(a.image, manifest)
    rng = np.random.default_rng(a.seed)
    rand = [(rng.uniform(-1, 1, w.shape) / np.sqrt(w.shape[1]), rng.uniform(-1, 1, b.shape) / np.sqrt(w.shape[1]))
            for w, b in layers]
    write_image(tool, a.key, manifest, rand, "random", a.out)
    flip = layers[:-1] + [(-layers[-1][0], -layers[-1][1])]
    write_image(tool, a.key, manifest, flip, "sign-flip", a.out)
    print("faulty_images: %s/random.img, %s/sign-flip.img (from %s)" % (a.out, a.out, a.image))
    return 0


if __name__ == "__main__":
    sys.exit(main())
