#!/usr/bin/env bash
# The full flight-engine evaluation of a policy image (issue 14): 500
# episodes of each campaign (seed 1, the DLS baseline's scenarios), then the
# nominal campaign again under the 2 cm / 2 deg / 30 s gate.
#   policy/eval/evaluate.sh IMAGE OUT_DIR [JOBS] [EPISODES]
# Writes OUT_DIR/<campaign>/ (run_eval.sh) and OUT_DIR/nominal-2cm2deg/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
img=${1:?usage}; out=${2:?usage}; jobs=${3:-2}; n=${4:-500}
build=${SYNCARM_BUILD:-$root/build/default}
"$root/policy/eval/run_eval.sh" "$img" "$out" "$n" "$jobs" nominal spin-error large-target mismatch nav-noise
cfg=$("$root/policy/eval/gate_config.sh" "$out/gate-2cm2deg" 0.02 2.0)
"$build/bin/syncarm-mc" --guidance policy --image "$img" --public "$root/tests/data/keys/policy_test.pub" \
  --config "$cfg" --campaign nominal --episodes "$n" --seed 1 --jobs "$jobs" --series 0 --out "$out/nominal-2cm2deg"
