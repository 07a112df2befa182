#!/usr/bin/env bash
# The behaviour-cloning recipe of policy/images/ppo-bc-s1.img (DLS DAgger warm
# start, then PPO): the command of its model card, then export and signature.
# That image was trained by the in-process trainer before issue 14 and on the
# loop before the flight timing rule; today's trainer (rollout process,
# --overlap, env restarts at checkpoints) runs the same recipe but does not
# reproduce its bits. The shipped policy is pure PPO: train_shipped.sh.
#   policy/train/train_bc.sh RUN_DIR [BUILD_DIR] [KEY.sec]
# BUILD_DIR needs the targets syncarm_env, syncarm-image, syncarm-policy-check.
# KEY defaults to the test key tests/data/keys/policy_test.sec.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
run=${1:?usage: train_bc.sh RUN_DIR [BUILD_DIR] [KEY.sec]}
build=${2:-$root/build/default}
key=${3:-$root/tests/data/keys/policy_test.sec}
export MALLOC_MMAP_THRESHOLD_=67108864 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=67108864
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
/usr/bin/python3 "$root/policy/train/ppo.py" --out "$run" --build-dir "$build" \
  --seed 1 --campaign nominal --n-envs 16 --env-threads 1 --rollout 280 \
  --total-steps 2000000 --time-limit-s 2700 \
  --bc-iters 4 --bc-steps 350 --bc-updates 600 --bc-batch 256 --bc-lr 1e-3 --bc-std 0.05 \
  --critic-warmup-iters 3 --lr-actor 1e-5 --lr-critic 1e-4 --checkpoint-every 5 --resume
/usr/bin/python3 "$root/policy/export/export.py" --checkpoint "$run/checkpoint.pt" --key "$key" \
  --out "$run/ppo-bc-s1.img" --build-dir "$build"
"$build/bin/syncarm-policy-check" --image "$run/ppo-bc-s1.img" --golden "$run/ppo-bc-s1.golden.bin" \
  --public "$root/tests/data/keys/policy_test.pub"
