#!/usr/bin/env bash
# End-to-end test of the ground tool: keygen, pack (from a JSON manifest +
# raw float32 weights written here by Python's struct module, i.e. not by
# the C++ writer), sign, inspect, verify; then rejections (wrong key, one
# flipped byte, a manifest whose weights file is short); keygen's custody
# (secret key mode 0600, never over an existing key, the key id printed).
# Usage: cli_image_test.sh PATH/TO/syncarm-image [SECRET_KEY OUT_IMAGE]
set -euo pipefail
tool=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
python3 - <<'PY'
import json, random, struct
random.seed(3)
dims = [32, 4, 7]
params = []
for i, o in zip(dims, dims[1:]):
    params += [random.uniform(-0.5, 0.5) for _ in range(i * o)]  # W, out x in row-major
    params += [random.uniform(-0.1, 0.1) for _ in range(o)]      # b
open("weights.f32", "wb").write(struct.pack("<%df" % len(params), *params))
json.dump({"format": "syncarm-policy-weights/1", "model_id": "cli-test", "image_version": 7,
           "action_scale_rad_s": 0.05235987755982988,
           "layers": [{"in": 32, "out": 4, "activation": "tanh"},
                      {"in": 4, "out": 7, "activation": "identity"}],
           "obs_offset": [0.0] * 32, "obs_scale": [1.0] * 32, "weights": "weights.f32"},
          open("policy.json", "w"))
json.dump({"format": "syncarm-policy-weights/1", "model_id": "short", "image_version": 1,
           "action_scale_rad_s": 0.05, "layers": [{"in": 32, "out": 8, "activation": "tanh"}],
           "obs_offset": [0.0] * 32, "obs_scale": [1.0] * 32, "weights": "weights.f32"},
          open("short.json", "w"))
PY
fail() { echo "FAIL: $*" >&2; exit 1; }
"$tool" keygen --secret k.sec --public k.pub | tee keygen.txt
"$tool" keygen --secret other.sec --public other.pub
# Key custody (docs/key-custody.md): the secret key is the owner's only, a
# second keygen never overwrites a key, and keygen names the key id.
[[ $(stat -c %a k.sec) == 600 ]] || fail "secret key mode $(stat -c %a k.sec), want 600"
grep -q "key id $(head -c 16 k.pub)" keygen.txt || fail "keygen does not name the key id"
cp k.sec k.sec.orig
set +e
"$tool" keygen --secret k.sec --public new.pub 2>err.txt
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "never overwrites" err.txt || fail "keygen over a key: rc $rc"
cmp -s k.sec k.sec.orig && [[ ! -e new.pub ]] || fail "keygen touched an existing key"
"$tool" pack --manifest policy.json --out unsigned.img
[[ $(stat -c %s unsigned.img) -eq 1120 ]] || fail "image size"
"$tool" verify --public k.pub unsigned.img && fail "unsigned image verified"
"$tool" sign --key k.sec --in unsigned.img --out signed.img
"$tool" inspect signed.img | tee inspect.txt
grep -q "cli-test" inspect.txt || fail "inspect: model id"
grep -q "layers         2: 32 4 7" inspect.txt || fail "inspect: dims"
grep -q "image version  7" inspect.txt || fail "inspect: version"
"$tool" verify --public k.pub signed.img || fail "good image rejected"
"$tool" verify --public other.pub signed.img && fail "verified with the wrong key"
"$tool" verify --public other.pub --public k.pub signed.img || fail "key set rejected"
cp signed.img flipped.img
printf '\x55' | dd of=flipped.img bs=1 seek=500 conv=notrunc status=none
out=$("$tool" verify --public k.pub flipped.img) && fail "flipped byte verified"
grep -q "bad-crc" <<<"$out" || fail "flipped byte not bad-crc: $out"
set +e
"$tool" pack --manifest short.json --out x.img 2>err.txt
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "weights file has" err.txt || fail "short weights: rc $rc"
# Optional: the same image signed with another key (the fuzz seed uses the test key).
if [[ $# -ge 3 ]]; then "$tool" sign --key "$2" --in unsigned.img --out "$3"; fi
echo "cli_image_test: all checks passed"
