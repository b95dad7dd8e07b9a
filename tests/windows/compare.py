"""Compares the driver outputs of tests/windows/run: linux64 against win64 under wine.

    compare.py OUT_DIR NAME:RULE...

For each case NAME it reads OUT_DIR/NAME.{linux,windows} (stdout of the driver) and
NAME.{linux,windows}.rc (its exit status). "check ..." and "log ..." lines must be the same
text; numbers are compared by RULE:

    exact   the same %.17g text, that is the same double
    ulp:N   at most N units in the last place apart
    col:R   |a - b| <= R * max(|a|, |b|, S) + 1e-15, S the largest |value| of that column
            on linux: round-off noise around zero (1e-18 where a symmetric model has 0) is
            measured against the variable's scale, not against itself

Prints one summary line, then a "PROBLEM ..." line per case that failed; exits 0 either way
(the caller decides), 2 on a usage error.
"""

import math
import os
import struct
import sys

# What the parameter files of the resource cases set, as those cases print it:
# column (0 is the time): value.
EXPECTED = {
    "motor-resources": {1: 2000.0, 2: 200.0},  # T_max, omega_base = P_max / T_max
    "motor-unc": {1: 2000.0, 2: 200.0},
    "car-resources": {1: 40000.0},  # m_c
}
MAX_LISTED = 6
# Differences this small (in any SI unit of these models) are round-off around zero.
ABS_FLOOR = 1e-15


def ordered(x):
    """The double as an integer that counts ulps across zero."""
    i = struct.unpack("<q", struct.pack("<d", x))[0]
    return i if i >= 0 else -(i & 0x7FFFFFFFFFFFFFFF)


def read(out, name, platform):
    base = os.path.join(out, f"{name}.{platform}")
    try:
        with open(base + ".rc") as f:
            rc = f.read().strip()
        with open(base) as f:
            lines = f.read().splitlines()
    except OSError as e:
        return None, [], str(e)
    return rc, lines, None


def is_text(line):
    return line.startswith(("check", "log"))


def compare(out, name, rule):
    kind, _, arg = rule.partition(":")
    if kind not in ("exact", "ulp", "col"):
        raise SystemExit(f"compare.py: unknown rule '{rule}'")
    (lrc, lin, lerr), (wrc, win, werr) = read(out, name, "linux"), read(out, name, "windows")
    bad = []
    for platform, rc, err in (("linux", lrc, lerr), ("windows", wrc, werr)):
        if err or rc != "0":
            bad.append(f"{platform} driver exit {rc or err} (see {out}/{name}.{platform}.log)")
    for platform, lines in (("linux", lin), ("windows", win)):
        bad += [f"{platform}: {x}" for x in lines if x.startswith("check") and " FAILED" in x]
    if len(lin) != len(win):
        bad.append(f"{len(lin)} lines on linux, {len(win)} on windows")
    for i, (a, b) in enumerate(zip(lin, win)):
        if (is_text(a) or is_text(b)) and a != b:
            bad.append(f"line {i + 1}: linux '{a}', windows '{b}'")
    rows = [(i, a.split(), b.split()) for i, (a, b) in enumerate(zip(lin, win))
            if not is_text(a) and not is_text(b)]
    scale = {}
    for _, ta, _ in rows:
        for j, x in enumerate(ta):
            scale[j] = max(scale.get(j, 0.0), abs(float(x)))

    values = identical = listed = near_zero = 0
    worst_ulp, worst_col, worst_rel = 0, 0.0, 0.0
    for i, ta, tb in rows:
        if len(ta) != len(tb):
            bad.append(f"line {i + 1}: {len(ta)} values on linux, {len(tb)} on windows")
            continue
        for j, (x, y) in enumerate(zip(ta, tb)):
            values += 1
            if x == y:
                identical += 1
                continue
            fx, fy = float(x), float(y)
            ulps = abs(ordered(fx) - ordered(fy))
            big = max(abs(fx), abs(fy))
            ref = max(big, scale[j])
            rel = abs(fx - fy) / big if big else 0.0
            col = abs(fx - fy) / ref if ref else 0.0
            if math.isnan(rel) or math.isnan(col):
                rel = col = math.inf
            worst_ulp = max(worst_ulp, ulps)
            if abs(fx - fy) > ABS_FLOOR:
                worst_col, worst_rel = max(worst_col, col), max(worst_rel, rel)
            else:
                near_zero += 1
            ok = (kind == "ulp" and ulps <= int(arg)) or (
                kind == "col" and abs(fx - fy) <= float(arg) * ref + ABS_FLOOR)
            if not ok:
                listed += 1
                if listed <= MAX_LISTED:
                    bad.append(f"line {i + 1} column {j + 1}: linux {x}, windows {y} ({ulps} ulp, "
                               f"rel {rel:.3g}, {col:.3g} of the column's scale)")
    if listed > MAX_LISTED:
        bad.append(f"... {listed} values out of tolerance")

    for platform, lines in (("linux", lin), ("windows", win)):
        for c, want in EXPECTED.get(name, {}).items():
            try:
                got = float(lines[0].split()[c])
            except (IndexError, ValueError):
                got = math.nan
            if got != want:
                bad.append(f"{platform}: resources/parameters.toml not applied (column {c + 1} is "
                           f"{got}, expected {want}; see {out}/{name}.{platform}.log)")
        if name in EXPECTED and "log warnings 0 errors 0 fatal 0" not in lines:
            bad.append(f"{platform}: a warning or error at instantiation "
                       f"(see {out}/{name}.{platform}.log)")

    checks = sum(1 for x in win if x.startswith("check ") and (x.endswith(" ok") or " ok:" in x))
    if values == 0:
        text = f"{name} no values to compare"
    elif identical == values:
        text = f"{name} {values} values bit-identical"
    elif kind == "exact":
        text = f"{name} {identical}/{values} values bit-identical (required: all)"
    elif kind == "ulp":
        text = (f"{name} {identical}/{values} values bit-identical, the rest within "
                f"{worst_ulp} ulp (allowed {arg})")
    else:
        text = (f"{name} {identical}/{values} values bit-identical, max diff {worst_col:.2g} "
                f"of the column's scale (allowed {arg}; {worst_rel:.2g} relative to the value)")
        if near_zero:
            text += f", {near_zero} values near 0 within {ABS_FLOOR:g}"
    if checks:
        text += f", {checks} checks ok"
    return text, bad


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, parts, problems = argv[1], [], []
    for spec in argv[2:]:
        name, _, rule = spec.partition(":")
        text, bad = compare(out, name, rule)
        parts.append(text)
        if bad:
            problems.append(f"{name}: " + "; ".join(bad))
    print("; ".join(parts))
    for p in problems:
        print("PROBLEM " + p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
