#!/usr/bin/env bash
# build_variant.sh PRESET TARGET...: builds TARGETs in another preset's tree
# of this checkout (configured once): the cross tests compare its binaries
# with the default build's. aarch64 first installs the cross toolchain.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
preset=${1:?usage: build_variant.sh PRESET TARGET...}
shift
if [[ $preset == aarch64 ]]; then
  "$root/toolchain/bootstrap" --dds --cross
else
  "$root/toolchain/bootstrap" --dds
fi
cd "$root"
toolchain/configure "$preset"
cmake --build --preset "$preset" --target "$@"
