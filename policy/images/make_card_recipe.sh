#!/usr/bin/env bash
# Regenerates the model card policy/images/ppo-rSEED.md of a seed of issue 29's
# recipe (policy/train/train_recipe.sh) from its run folder, the image, its
# 500-episode gates (policy/eval/gates_table.py, seed 8675309) and DLS's beside
# it: the exact command that wrote the committed card.
#   policy/images/make_card_recipe.sh SEED RUN_DIR GATES_DIR [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
seed=${1:?usage}; run=${2:?usage}; gates=${3:?usage}; build=${4:-build/default}
name=ppo-r$seed
picked=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['checkpoint'])" "$run/selection.json")
evals=""; base=""
for c in nominal spin-error mismatch large-target nav-noise; do
  for g in 5cm5deg 2cm2deg; do
    [ -f "$gates/$name/$c-$g/summary.json" ] && evals="$evals $gates/$name/$c-$g"
    [ -f "$gates/dls/$c-$g/summary.json" ] && base="$base $gates/dls/$c-$g"
  done
done
/usr/bin/python3 policy/export/model_card.py --run "$run" --image "policy/images/$name.img" --build-dir "$build" \
  --command "$(cat <<CMD
policy/train/train_recipe.sh RUN $seed   # trains, selects by flying, exports and checks; it runs:
$(sed -n '/ppo.py/,/--resume$/p' policy/train/train_recipe.sh | sed 's/"\$root\/\([^"]*\)"/\1/; s/"\$run"/RUN/; s/"\$build"/BUILD/; s/"\$seed"/'"$seed"'/; s/"\$limit"/3300/')
CMD
)" \
  --export-command "# select_by_flying.py RUN picked $picked (RUN/selection.json); train_recipe.sh then ran
/usr/bin/python3 policy/export/export.py --checkpoint RUN/$picked.pt --key tests/data/keys/policy_test.sec \\
    --out RUN/$name.img --build-dir BUILD --model-id $name   # and syncarm-policy-check on its golden file" \
  --eval $evals --baseline $base \
  --eval-commands "policy/eval/gates_table.py --out GATES --episodes 500 --jobs 2 -- $name=policy/images/$name.img dls=dls   # seed 8675309; both gates, or CAMPAIGN:GATE" \
  --notes docs/results/recipe/card_notes.md --out "policy/images/$name.md"
