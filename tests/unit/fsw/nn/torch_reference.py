#!/usr/bin/python3
"""PyTorch reference for the flight MLP (golden from a different tool).

Usage: torch_reference.py MANIFEST OBS_F32 OUT_F64
Builds torch.nn.Linear/Tanh layers from a syncarm weights manifest (ICD
docs/icd/policy-image.md), runs the SPEC §6 pipeline in float64 on the N x 32
observations of OBS_F32 (little-endian float32) and writes the N x 7 unclipped
mean outputs to OUT_F64 (little-endian float64)."""
import json
import pathlib
import sys

import torch


def main(manifest, obs_path, out_path):
    m = json.loads(pathlib.Path(manifest).read_text())
    raw = pathlib.Path(manifest).parent.joinpath(m["weights"]).read_bytes()
    flat = torch.frombuffer(bytearray(raw), dtype=torch.float32).double()
    layers, at = [], 0
    for spec in m["layers"]:
        lin = torch.nn.Linear(spec["in"], spec["out"]).double()
        n = spec["in"] * spec["out"]
        with torch.no_grad():
            lin.weight.copy_(flat[at:at + n].reshape(spec["out"], spec["in"]))
            lin.bias.copy_(flat[at + n:at + n + spec["out"]])
        at += n + spec["out"]
        layers.append(lin)
        if spec["activation"] == "tanh":
            layers.append(torch.nn.Tanh())
    net = torch.nn.Sequential(*layers).eval()
    off = torch.tensor(m["obs_offset"], dtype=torch.float32).double()
    scale = torch.tensor(m["obs_scale"], dtype=torch.float32).double()
    obs = torch.frombuffer(bytearray(pathlib.Path(obs_path).read_bytes()), dtype=torch.float32)
    obs = obs.double().reshape(-1, 32)
    with torch.inference_mode():
        mean = net((obs - off) * scale)[:, :7]
    pathlib.Path(out_path).write_bytes(mean.contiguous().numpy().astype("<f8").tobytes())


if __name__ == "__main__":
    main(*sys.argv[1:4])
