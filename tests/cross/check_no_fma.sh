#!/usr/bin/env bash
# check_no_fma.sh BUILD_DIR [OBJDUMP]: fails if any object of the trajectory
# code (fsw/, sim/) in BUILD_DIR holds a fused multiply-add instruction. The
# compiler flags forbid them (-ffp-contract=off, docs/determinism.md); this
# checks what the compiler actually emitted (GCC 12's SLP vectorizer once
# fused under that flag). x86-64: vfmadd*, vfmsub*, vfnmadd*, vfnmsub*,
# vfmaddsub*, vfmsubadd*; aarch64: fmadd, fmsub, fnmadd, fnmsub, fmla, fmls,
# fcmla.
set -euo pipefail
build=${1:?usage: check_no_fma.sh BUILD_DIR [OBJDUMP]}
objdump=${2:-objdump}
pattern='\s(vf(n)?m(add|sub)[a-z0-9]*|vfmaddsub[a-z0-9]*|vfmsubadd[a-z0-9]*|f(n)?madd|f(n)?msub|fmla|fmls|fcmla)\s'
objects=()
for dir in fsw sim; do
  [[ -d $build/$dir ]] && while IFS= read -r o; do objects+=("$o"); done < <(find "$build/$dir" -name '*.o' | sort)
done
(( ${#objects[@]} > 0 )) || { echo "check_no_fma: no objects under $build/{fsw,sim}" >&2; exit 1; }
bad=0
for o in "${objects[@]}"; do
  n=$("$objdump" -d --no-show-raw-insn "$o" | grep -cE "$pattern" || true)
  if (( n > 0 )); then
    echo "check_no_fma: $n fused instruction(s) in ${o#"$build"/}:" >&2
    "$objdump" -d --no-show-raw-insn "$o" | grep -E "$pattern" | head -3 >&2
    bad=1
  fi
done
echo "check_no_fma: ${#objects[@]} objects in $build, $( ((bad)) && echo 'FUSED INSTRUCTIONS FOUND' || echo 'no fused multiply-add')"
exit $bad
