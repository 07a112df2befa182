#!/usr/bin/env bash
# Regenerates policy/images/ppo-bc-s1.md (the model card) from the run folder out/train/h6-s1,
# the image and docs/results/{policy,dls}: the exact command that wrote the committed card.
set -euo pipefail
cd /work/main
evals=""; for c in nominal spin-error large-target mismatch; do [ -f docs/results/policy/ppo-bc-s1/${c}_summary.json ] && evals="$evals docs/results/policy/ppo-bc-s1/$c"; done
base=""; for c in nominal spin-error large-target mismatch; do [ -f docs/results/dls/${c}_summary.json ] && base="$base docs/results/dls/$c"; done
extra=""; [ -f docs/results/policy/ppo-bc-s1/nominal-2cm2deg_summary.json ] && extra="docs/results/policy/ppo-bc-s1/nominal-2cm2deg"
/usr/bin/python3 policy/export/model_card.py --run out/train/h6-s1 --image policy/images/ppo-bc-s1.img --build-dir build/h6 \
  --command "$(cat <<'CMD'
# 1. training (policy/train/train_shipped.sh runs this ppo.py command, then export):
nice -n -5 policy/train/train_shipped.sh out/train/h6-s1 build/h6
#    = /usr/bin/python3 policy/train/ppo.py --out out/train/h6-s1 --build-dir build/h6 --seed 1 --campaign nominal \
#        --n-envs 16 --env-threads 2 --rollout 256 --total-steps 2000000 --time-limit-s 2700 \
#        --bc-iters 4 --bc-steps 350 --bc-updates 600 --bc-batch 256 --bc-lr 1e-3 --bc-std 0.05 \
#        --critic-warmup-iters 3 --lr-actor 1e-5 --lr-critic 1e-4 --checkpoint-every 2 --resume
# 2. stopped by SIGTERM right after the iteration-16 checkpoint (wall 1370 s) to leave the
#    machine to the 4 x 500-episode evaluation, then finalized from that checkpoint
#    (no further training: it writes summary.json and reward.png):
/usr/bin/python3 policy/train/ppo.py <the same arguments> --total-steps 65536 --quiet
CMD
)" \
  --export-command "/usr/bin/python3 policy/export/export.py --checkpoint out/train/h6-s1/checkpoint.pt --key tests/data/keys/policy_test.sec --out policy/images/ppo-bc-s1.img --build-dir build/h6 --image-version 1 --model-id ppo-bc-s1" \
  --eval $evals $extra --baseline $base \
  --eval-commands "SYNCARM_BUILD=build/h6 policy/eval/run_eval.sh policy/images/ppo-bc-s1.img out/h6/eval 500 2 <campaign>   # nominal spin-error large-target mismatch" \
                  "policy/eval/publish.sh out/h6/eval docs/results/policy/ppo-bc-s1 <campaign>" \
                  "build/h6/bin/syncarm-mc --guidance policy --image policy/images/ppo-bc-s1.img --public tests/data/keys/policy_test.pub --config out/h6/scenario_2cm2deg.json --campaign nominal --episodes 500 --seed 1 --jobs 1 --series 0 --out out/h6/eval-2cm2deg/nominal   # scenario.json with success 2 cm / 2 deg / 30 s" \
  --config-note "written by the finalizing call (step 2 above): total_steps 65536 and quiet True are that call's; the training call had total_steps 2000000 and no --quiet, all else identical" --out policy/images/ppo-bc-s1.md
