#!/usr/bin/env bash
# Makes a copy of the scenario and its flight table with another success gate
# (the 2 cm / 2 deg row of docs/results/policy):
#   policy/eval/gate_config.sh OUT_DIR POSITION_M ANGLE_DEG
# Writes OUT_DIR/sim/models/scenario.json (+ the URDF) and
# OUT_DIR/fsw/config/flight.cfg, the same relative layout as the source tree,
# and prints the scenario path for `syncarm-mc --config`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=${1:?usage}; pos=${2:?usage}; deg=${3:?usage}
mkdir -p "$out/sim" "$out/fsw"
cp -r "$root/sim/models" "$out/sim/"
cp -r "$root/fsw/config" "$out/fsw/"
cfg="$out/fsw/config/flight.cfg"
sed -i -e "s/^success_position_m .*/success_position_m $pos/" -e "s/^success_angle_deg .*/success_angle_deg $deg/" "$cfg"
grep -q "^success_position_m $pos$" "$cfg" && grep -q "^success_angle_deg $deg$" "$cfg"
echo "$out/sim/models/scenario.json"
