#!/usr/bin/env bash
# Regenerates policy/images/ppo-s1.md (the model card) from the training run
# folder (default /work/runs/ppo-s1), the image and docs/results/policy/ppo-s1:
# the exact command that wrote the committed card.
#   policy/images/make_card_ppo-s1.sh [RUN_DIR] [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
run=${1:-/work/runs/ppo-s1}; build=${2:-build/default}
res=docs/results/policy/ppo-s1
evals=""; for c in nominal spin-error large-target mismatch nominal-2cm2deg; do
  [ -f $res/${c}_summary.json ] && evals="$evals $res/$c"; done
base=""; for c in nominal spin-error large-target mismatch; do base="$base docs/results/dls/$c"; done
/usr/bin/python3 policy/export/model_card.py --run "$run" --image policy/images/ppo-s1.img --build-dir "$build" \
  --command "$(cat <<'CMD'
# policy/train/train_shipped.sh RUN 1 runs this ppo.py command (then export and the golden check);
# the run itself was started by hand with the same arguments plus the paths (no --resume: a fresh run):
/usr/bin/python3 policy/train/ppo.py --out /work/runs/ppo-s1 --config sim/models/scenario.json --build-dir BUILD \
    --seed 1 --lr-actor 1e-4 --lr-critic 3e-4 --ent-coef 0 \
    --total-steps 12000000 --time-limit-s 3300 --keep-every-s 600 --quiet
CMD
)" \
  --export-command "/usr/bin/python3 policy/export/export.py --checkpoint /work/runs/ppo-s1/checkpoint.pt --key tests/data/keys/policy_test.sec --out policy/images/ppo-s1.img --build-dir build/default --model-id ppo-s1" \
  --eval $evals --baseline $base \
  --eval-commands "policy/eval/evaluate.sh policy/images/ppo-s1.img out/eval/ppo-s1 2 500   # 4 campaigns x 500, then nominal at 2 cm / 2 deg" \
                  "policy/eval/publish.sh out/eval/ppo-s1 $res nominal spin-error large-target mismatch nominal-2cm2deg" \
  --notes docs/results/policy/ppo-s1/card_notes.md --out policy/images/ppo-s1.md
