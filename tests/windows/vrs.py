"""Value references from an FMI 2.0 model description, for tests/windows/run:

    vrs.py MODEL_DESCRIPTION.xml TYPE NAME...              the named variables, in order
    vrs.py MODEL_DESCRIPTION.xml TYPE --causality C[,C]    every TYPE variable of those causalities

prints them comma-separated (so that the cases name variables, not numbers that move when a
variable is added)."""

import sys
import xml.etree.ElementTree as ET


def main():
    path, kind, *rest = sys.argv[1:]
    variables = [
        (v.get("name"), int(v.get("valueReference")), v.get("causality", "local"))
        for v in ET.parse(path).getroot().iter("ScalarVariable")
        if v.find(kind) is not None
    ]
    if rest[:1] == ["--causality"]:
        wanted = set(rest[1].split(","))
        vrs = [vr for _, vr, c in variables if c in wanted]
    else:
        by_name = {n: vr for n, vr, _ in variables}
        missing = [n for n in rest if n not in by_name]
        if missing:
            sys.exit(f"vrs.py: no {kind} variable {', '.join(missing)} in {path}")
        vrs = [by_name[n] for n in rest]
    print(",".join(map(str, vrs)))


main()
