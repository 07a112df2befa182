#!/usr/bin/env bash
# expect_failure.sh PATTERN CMD...: passes when CMD exits non-zero (not by a
# signal) and its stderr matches PATTERN.
set -u
pattern=$1
shift
err=$("$@" 2>&1 >/dev/null)
rc=$?
echo "exit $rc: $err"
if ((rc == 0 || rc > 128)); then echo "expected a clean non-zero exit"; exit 1; fi
grep -q -- "$pattern" <<<"$err" || { echo "stderr does not mention '$pattern'"; exit 1; }
