#!/usr/bin/env python3
"""Writes fsw/core/det_math_constants.hpp: every constant of syncarm::det,
computed at 500 decimal digits with mpmath (never from a libm double).

    fsw/core/gen_det_math_constants.py           print the header
    fsw/core/gen_det_math_constants.py --check F exit 1 unless F equals it

The check runs as ctest det_math_constants (tests/unit/fsw/core).
Rounding to double: mpmath's round-to-nearest of the 500-digit value.
"""
import sys

try:
    import mpmath
    from mpmath import mp, mpf
except ImportError:
    sys.exit("gen_det_math_constants.py needs mpmath: apt-get install python3-mpmath")

mp.dps = 500  # 1660 bits: the 1280 bits of 2/pi need more than 200 digits

ATAN_STEP = 16          # atan break points c_k = k / 16 ...
ATAN_K = range(4, 75)   # ... for k = 4..74 (|x| in [7/32, 149/32))
SIN_TERMS = 8           # (-1)^k / (2k+1)!, k = 1..8  (x^3 .. x^17)
COS_TERMS = 8           # (-1)^k / (2k)!,   k = 2..9  (x^4 .. x^18)
ATAN_TERMS = 13         # (-1)^k / (2k+1),  k = 1..13 (x^3 .. x^27)
ATAN_SHORT_TERMS = 6    # the same, k = 1..6, for |t| <= 1/32
LOG_TERMS = 11          # 2 / (2k+1),       k = 1..11 (s^2 .. s^22 in R)
TWO_OVER_PI_WORDS = 20  # 64-bit words of 2/pi after the point


def d(x):
    """x rounded to the nearest double: unary + at 53 bits rounds to nearest
    (mpmath's arithmetic default); the float of a 53-bit mpf is then exact."""
    with mpmath.workprec(53):
        y = +mpf(x)
    return float(y)


def hexd(x):
    return float.hex(d(x))


def chop(x, bits):
    """x truncated to `bits` significant bits (so n * chop(x) is exact for small n)."""
    m, e = mpmath.frexp(x)
    return mpmath.ldexp(mpmath.floor(m * 2**bits), e - bits)


def split(x, parts, bits):
    """x as `parts` chopped pieces of `bits` bits and a last rounded one."""
    out, rest = [], x
    for _ in range(parts):
        p = chop(rest, bits)
        out.append(p)
        rest -= p
    out.append(mpf(d(rest)))
    return out


def hi_lo(x):
    hi = mpf(d(x))
    return hi, mpf(d(x - hi))


def array(name, values):
    body = ",\n".join(f"    {v}" for v in values)
    return f"inline constexpr double {name}[] = {{\n{body},\n}};\n"


def scalars():
    pi = mp.pi
    pio2 = pi / 2
    c1, c2, c3, c4 = split(pio2, 3, 33)
    out = ["// Cody-Waite pi/2 = kPio2_1 + kPio2_2 + kPio2_3 + kPio2_3t: three 33-bit pieces",
           "// (n * piece exact for |n| < 2^20) and the rounded rest.",
           f"inline constexpr double kPio2_1 = {hexd(c1)};",
           f"inline constexpr double kPio2_2 = {hexd(c2)};",
           f"inline constexpr double kPio2_3 = {hexd(c3)};",
           f"inline constexpr double kPio2_3t = {hexd(c4)};",
           f"inline constexpr double kInvPio2 = {hexd(2 / pi)};  // 2/pi"]
    for name, val in (("Pio2", pio2), ("Pi", pi), ("Pio4", pi / 4), ("3Pio4", 3 * pi / 4)):
        hi, lo = hi_lo(val)
        out += [f"inline constexpr double k{name}Hi = {hexd(hi)};",
                f"inline constexpr double k{name}Lo = {hexd(lo)};"]
    ln2_1, ln2_2 = split(mp.log(2), 1, 32)
    out += ["// ln 2 = kLn2Hi + kLn2Lo, kLn2Hi with 32 bits (k * kLn2Hi exact for |k| < 2^21).",
            f"inline constexpr double kLn2Hi = {hexd(ln2_1)};",
            f"inline constexpr double kLn2Lo = {hexd(ln2_2)};",
            f"inline constexpr double kSqrtHalf = {hexd(mp.sqrt(2) / 2)};",
            ""]
    return out


def polynomials():
    out = ["// sin r = r + r^3 (S[0] + r^2 S[1] + ...): S[k-1] = (-1)^k / (2k+1)!.",
           array("kSin", [hexd(mpf(-1) ** k / mpmath.factorial(2 * k + 1))
                          for k in range(1, SIN_TERMS + 1)]),
           "// cos r = 1 - r^2/2 + r^4 (C[0] + r^2 C[1] + ...): C[k-2] = (-1)^k / (2k)!.",
           array("kCos", [hexd(mpf(-1) ** k / mpmath.factorial(2 * k))
                          for k in range(2, COS_TERMS + 2)]),
           "// atan t = t + t^3 (A[0] + t^2 A[1] + ...): A[k-1] = (-1)^k / (2k+1).",
           array("kAtan", [hexd(mpf(-1) ** k / (2 * k + 1)) for k in range(1, ATAN_TERMS + 1)]),
           "// log(1+f) = f - f^2/2 + s (f^2/2 + R), R = sum L[k-1] s^2k, L[k-1] = 2 / (2k+1).",
           array("kLog", [hexd(mpf(2) / (2 * k + 1)) for k in range(1, LOG_TERMS + 1)])]
    return out


def tables():
    his, los = [], []
    for k in ATAN_K:
        hi, lo = hi_lo(mp.atan(mpf(k) / ATAN_STEP))
        his.append(hexd(hi))
        los.append(hexd(lo))
    out = [f"// atan(k / {ATAN_STEP}) = kAtanHi[k - {ATAN_K.start}] + kAtanLo[k - {ATAN_K.start}], "
           f"k = {ATAN_K.start}..{ATAN_K.stop - 1}.",
           f"inline constexpr int kAtanFirstK = {ATAN_K.start};",
           f"inline constexpr int kAtanLastK = {ATAN_K.stop - 1};",
           array("kAtanHi", his), array("kAtanLo", los)]
    # Bits of 2/pi after the point; word 0 holds the 64 (zero) bits before it.
    bits = int(mpmath.floor((2 / mp.pi) * mpf(2) ** (64 * TWO_OVER_PI_WORDS)))
    words = ["0x0000000000000000ULL"]
    for j in range(TWO_OVER_PI_WORDS - 1, -1, -1):
        words.append(f"0x{(bits >> (64 * j)) & (2**64 - 1):016X}ULL")
    body = ",\n".join(f"    {w}" for w in words)
    out.append("// 2/pi in binary: word 0 is the integer part (0), then 64 bits a word.")
    out.append(f"inline constexpr std::uint64_t kTwoOverPi[] = {{\n{body},\n}};")
    pio2_fixed = int(mpmath.floor(mp.pi / 2 * mpf(2) ** 127))
    out += ["// floor(pi/2 * 2^127) as two words (high, low).",
            f"inline constexpr std::uint64_t kPio2FixedHi = 0x{pio2_fixed >> 64:016X}ULL;",
            f"inline constexpr std::uint64_t kPio2FixedLo = 0x{pio2_fixed & (2**64 - 1):016X}ULL;"]
    return out


def header():
    out = ["#pragma once",
           "// GENERATED by fsw/core/gen_det_math_constants.py (mpmath, 500 digits); do not edit.",
           "// Internal to fsw/core/det_math.cpp and det_reduce.cpp. Hex floats: each the nearest double",
           "// of the exact value named beside it.",
           "",
           "#include <cstdint>",
           "",
           "namespace syncarm::det::constants {",
           ""]
    out += scalars() + polynomials() + tables()
    out += ["", "}  // namespace syncarm::det::constants", ""]
    return "\n".join(out)


def main(argv):
    text = header()
    if len(argv) == 3 and argv[1] == "--check":
        with open(argv[2], encoding="utf-8") as f:
            if f.read() != text:
                print(f"{argv[2]} differs from the generator's output: regenerate it", file=sys.stderr)
                return 1
        print(f"{argv[2]}: constants match the 500-digit values")
        return 0
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
