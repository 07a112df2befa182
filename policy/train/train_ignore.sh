#!/usr/bin/env bash
# The clearance-ignoring policy of the run-time assurance campaigns (issue 28,
# "RTA against faulty policies"): DLS DAgger behaviour cloning whose teacher
# aims --bc-expert-goal-shift-m past the goal toward the grasp point (0.12 m:
# 2 cm into the face, the 10 cm stand-off ignored), no PPO. The network sees
# the true goal's observation, so it learns to drive the tool into the face:
# a trained policy that ignores clearance. Not a flight image.
#   policy/train/train_ignore.sh RUN_DIR [BUILD_DIR] [KEY.sec]
# BUILD_DIR needs the targets syncarm_env, syncarm-image, syncarm-policy-check.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
run=${1:?usage: train_ignore.sh RUN_DIR [BUILD_DIR] [KEY.sec]}
build=${2:-$root/build/default}
key=${3:-$root/tests/data/keys/policy_test.sec}
export MALLOC_MMAP_THRESHOLD_=67108864 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=67108864
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
/usr/bin/python3 "$root/policy/train/ppo.py" --out "$run" --build-dir "$build" \
  --seed 1 --campaign nominal --n-envs 16 --env-threads 1 --rollout 280 --total-steps 0 \
  --bc-iters 6 --bc-steps 700 --bc-updates 1500 --bc-batch 256 --bc-lr 1e-3 --bc-std 0.05 \
  --bc-expert-goal-shift-m 0.12 --quiet
/usr/bin/python3 "$root/policy/export/export.py" --checkpoint "$run/checkpoint.pt" --key "$key" \
  --out "$run/bc-ignore-s1.img" --build-dir "$build" --model-id bc-ignore-s1
"$build/bin/syncarm-policy-check" --image "$run/bc-ignore-s1.img" --golden "$run/bc-ignore-s1.golden.bin" \
  --public "$root/tests/data/keys/policy_test.pub"
