#!/usr/bin/env python3
"""The agent step has one source (issue 27, STYLE 7b): the rate table,
fsw/exec/rate_group_table.hpp (exec::periodS, exec::kAgentStepS); C++ calls
it, Python reads it from the env module (syncarm_env.AGENT_STEP_S, the env's
agent_step) or from a run's summary.json (agent_step_s). This check fails
where the period is computed or written again.

    toolchain/checks/check_periods.py [ROOT]     (default: this repo)

C++ (.cpp .hpp .h .cc) under fsw/ sim/ hil/ toolchain/ policy/ tests/, with
comments and string literals blanked:
  product   the control period (controlPeriod, kMinorFrameS) times the ticks
            per step (ticksPerStep, kGuidancePeriodTicks, a group's divisor),
            in either order, either factor perhaps in static_cast<double>( ).
            A tick count times the control period, e.g.
            static_cast<double>(n * ticksPerStep) * controlPeriod (the time
            of a tick), is no period and passes.
  literal   outside tests/: 0.3, 0.01, 30.0 or 30 as an operand of * or /;
            a controlPeriod or ticksPerStep field initialized with a number.
Python (.py) under policy/ and toolchain/, on its tokens (comments and
strings do not count):
  product   a control period name (control_period, CONTROL_PERIOD_S) times a
            ticks-per-step name (ticks_per_step, TICKS_PER_STEP), dotted or not.
  literal   0.3 or 0.01 as an operand of + - * / // %; 30 as an operand of *
            or / in a statement that also names a time (tick, period, dt,
            step_s, agent_step) or holds 0.3 or 0.01; 0.3, 0.01 or 30
            assigned to, or passed as, such a name.
Exempt: the source, fsw/exec/rate_group_table.hpp and fsw/exec/exec_config.hpp.
Prints every violation as PATH:LINE: rule: text and exits 1 when there is
one, 0 when there is none, 2 for a bad argument.
"""
import io
import re
import sys
import tokenize

from tree_check import run, source_files, strip_comments_and_strings

CXX_FOLDERS = ("fsw", "sim", "hil", "toolchain", "policy", "tests")
PY_FOLDERS = ("policy", "toolchain")
CXX_SOURCES = (".cpp", ".hpp", ".h", ".cc")
EXEMPT = {"fsw/exec/rate_group_table.hpp", "fsw/exec/exec_config.hpp"}

# One operand: an optional static_cast<double>( around a name reached by
# . -> :: [i] from other names; the name itself is captured.
_QUAL = r"(?:[A-Za-z_]\w*\s*(?:\[[^\]\n]*\]\s*)?(?:\.|->|::)\s*)*"


def _operand(names):
    return (r"(?<![\w.>:])(?:static_cast\s*<\s*double\s*>\s*\(\s*)?" + _QUAL +
            r"(?:%s)\b(?:\s*\))?" % names)


_PERIOD = r"controlPeriod|kMinorFrameS"
_TICKS = r"ticksPerStep|kGuidancePeriodTicks|divisor"
# period * ticks: flagged wherever it stands.
CXX_PERIOD_TIMES_TICKS = re.compile(_operand(_PERIOD) + r"\s*\*\s*" + _operand(_TICKS))
# ticks * period: flagged unless the ticks operand ends a product (n * ticks) * period.
CXX_TICKS_TIMES_PERIOD = re.compile(_operand(_TICKS) + r"\s*\*\s*" + _operand(_PERIOD))
# (a ' is a digit separator: 30'000 is no 30)
_NUMBER = r"(?<![\w.'])(?:0?\.30?|0?\.01|30\.0?|30)(?![\w.'])"
CXX_LITERAL = re.compile(r"[*/]\s*%s|%s\s*[*/]" % (_NUMBER, _NUMBER))
CXX_FIELD = re.compile(r"\b(?:controlPeriod|ticksPerStep)\s*(?:=|\{)\s*[-+]?[\d.]")

PY_TIME_NAME = re.compile(r"(?i)tick|period|(?:^|_)dt(?:$|_)|step_s\b|agent_step")
PY_PERIOD_NAME = re.compile(r"(?i)^control_period(?:_s)?$")
PY_TICKS_NAME = re.compile(r"(?i)^ticks_per_step$")
PY_ARITH = {"+", "-", "*", "/", "//", "%"}


def cxx_violations(rel, raw):
    code = strip_comments_and_strings(raw)
    lines = raw.splitlines()
    hits = []

    def add(pos, rule):
        no = code.count("\n", 0, pos) + 1
        hits.append(f"{rel}:{no}: {rule}: {lines[no - 1].strip()}")

    for m in CXX_PERIOD_TIMES_TICKS.finditer(code):
        add(m.start(), "control period x ticks per step (use exec::periodS)")
    for m in CXX_TICKS_TIMES_PERIOD.finditer(code):
        if not code[:m.start()].rstrip().endswith("*"):
            add(m.start(), "ticks per step x control period (use exec::periodS)")
    if not rel.startswith("tests/"):
        for m in CXX_LITERAL.finditer(code):
            add(m.start(), "period literal (use exec::kMinorFrameS, kGuidancePeriodTicks, kAgentStepS)")
        for m in CXX_FIELD.finditer(code):
            add(m.start(), "period field set to a number (use the rate table's constants)")
    return hits


def _py_operands(toks):
    """Tokens with each dotted name (a.b.c) merged into one NAME token named by its last part."""
    out, i = [], 0
    while i < len(toks):
        t = toks[i]
        if t.type == tokenize.NAME:
            j = i
            while j + 2 < len(toks) and toks[j + 1].string == "." and toks[j + 2].type == tokenize.NAME:
                j += 2
            out.append(toks[j]._replace(start=t.start))
            i = j + 1
        else:
            out.append(t)
            i += 1
    return out


def _statements(raw):
    """The code tokens (no comments, strings, newlines) of each logical line."""
    stmt = []
    skip = {tokenize.COMMENT, tokenize.STRING, tokenize.NL, tokenize.INDENT, tokenize.DEDENT,
            tokenize.ENCODING}
    for t in tokenize.generate_tokens(io.StringIO(raw).readline):
        if t.type in (tokenize.NEWLINE, tokenize.ENDMARKER):
            if stmt:
                yield _py_operands(stmt)
            stmt = []
        elif t.type not in skip and not (t.type == tokenize.OP and t.string in "()[]{}"):
            stmt.append(t)
    if stmt:
        yield _py_operands(stmt)


def _value(t):
    try:
        return float(t.string.replace("_", "")) if t.type == tokenize.NUMBER else None
    except ValueError:
        return None


def py_violations(rel, raw):
    lines = raw.splitlines()
    hits = []

    def add(t, rule):
        hits.append(f"{rel}:{t.start[0]}: {rule}: {lines[t.start[0] - 1].strip()}")

    try:
        statements = list(_statements(raw))
    except (tokenize.TokenError, SyntaxError, IndentationError) as e:
        return [f"{rel}: cannot tokenize: {e}"]
    for s in statements:
        names_time = any(t.type == tokenize.NAME and PY_TIME_NAME.search(t.string) for t in s)
        small = any(_value(t) in (0.3, 0.01) for t in s)
        for i, t in enumerate(s):
            prev = s[i - 1] if i > 0 else None
            nxt = s[i + 1] if i + 1 < len(s) else None
            ops = {x.string for x in (prev, nxt) if x is not None and x.type == tokenize.OP}
            v = _value(t)
            if v in (0.3, 0.01) and ops & PY_ARITH:
                add(t, "period literal in arithmetic (read agent_step_s / AGENT_STEP_S)")
            elif v == 30 and ops & {"*", "/"} and (names_time or small):
                add(t, "ticks-per-step literal (read TICKS_PER_STEP / agent_step_s)")
            elif (v in (0.3, 0.01, 30) and prev is not None and prev.string == "=" and i >= 2
                  and s[i - 2].type == tokenize.NAME and PY_TIME_NAME.search(s[i - 2].string)):
                add(t, "period name set to a literal (read it from the env module or summary.json)")
            if (t.type == tokenize.NAME and nxt is not None and nxt.string == "*" and i + 2 < len(s)
                    and s[i + 2].type == tokenize.NAME):
                a, b = t.string, s[i + 2].string
                if ((PY_PERIOD_NAME.match(a) and PY_TICKS_NAME.match(b))
                        or (PY_TICKS_NAME.match(a) and PY_PERIOD_NAME.match(b))):
                    add(t, "control period x ticks per step (read AGENT_STEP_S / agent_step_s)")
    return hits


def violations(root):
    found = []
    for rel, path in source_files(root, CXX_FOLDERS, CXX_SOURCES):
        if rel not in EXEMPT:
            with open(path, encoding="utf-8", errors="replace") as f:
                found += cxx_violations(rel, f.read())
    for rel, path in source_files(root, PY_FOLDERS, (".py",)):
        with open(path, encoding="utf-8", errors="replace") as f:
            found += py_violations(rel, f.read())
    return found


def main(argv):
    return run(argv, __doc__, violations,
               lambda n: f"{n} period(s) computed or written outside fsw/exec/rate_group_table.hpp",
               "the agent step is computed only in fsw/exec/rate_group_table.hpp")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
