#!/usr/bin/env bash
# Trains the shipped pure-PPO policy (policy/images/ppo-s<SEED>.img) with the
# exact command of its model card, then exports, signs and checks it.
#   policy/train/train_shipped.sh RUN_DIR [SEED] [BUILD_DIR] [KEY.sec] [TIME_LIMIT_S]
# Pure PPO from scratch: no expert, no behaviour cloning, no warm start. The
# paper's network and PPO settings (ppo.py's defaults), with ours on top:
# actor lr 1e-4 (paper 1e-5), critic lr 3e-4, no entropy bonus (paper 0.01);
# docs/results/policy has the ablation. Stops at TIME_LIMIT_S of wall time
# (default 3300: the issue's 60 min budget less the export); --resume lets
# an interrupted call continue bit-identically from its last checkpoint.
# BUILD_DIR needs the targets syncarm_env, syncarm-image, syncarm-policy-check.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
run=${1:?usage: train_shipped.sh RUN_DIR [SEED] [BUILD_DIR] [KEY.sec] [TIME_LIMIT_S]}
seed=${2:-1}
build=${3:-$root/build/default}
key=${4:-$root/tests/data/keys/policy_test.sec}
limit=${5:-3300}
name=ppo-s$seed
export MALLOC_MMAP_THRESHOLD_=67108864 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=67108864
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
/usr/bin/python3 "$root/policy/train/ppo.py" --out "$run" --build-dir "$build" --seed "$seed" \
  --lr-actor 1e-4 --lr-critic 3e-4 --ent-coef 0 \
  --total-steps 12000000 --time-limit-s "$limit" --keep-every-s 600 --quiet --resume
/usr/bin/python3 "$root/policy/export/export.py" --checkpoint "$run/checkpoint.pt" --key "$key" \
  --out "$run/$name.img" --build-dir "$build" --model-id "$name"
"$build/bin/syncarm-policy-check" --image "$run/$name.img" --golden "$run/$name.golden.bin" \
  --public "$root/tests/data/keys/policy_test.pub"
