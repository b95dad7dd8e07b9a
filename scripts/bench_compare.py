"""The C-ABI throughput benches of this tree against those of a baseline revision, in one
run, interleaved so that the machine's noise hits both alike; prints one line per figure with
both medians and their ratio.

    scripts/bench-compare [REV] [--reps N] [--seconds S]      (REV defaults to HEAD)

The baseline is checked out into target/bench-base/<rev> (a git worktree) and built there
once; a later call with the same revision reuses it. Figures: TractionMotor (10 s traction
window, Ts = 20 us) and MotorCar with its default integrator and its bench's baseline one
(100 km/h hold, h = 1e-4 s), each in simulated seconds per wall second ("x real time").
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCHES = [  # (package, arguments for one measurement)
    ("fmu-motor", ["10", "1"]),
    ("fmu-vehicle", ["3", "1"]),
]
FIGURE = re.compile(r"([0-9.]+) x real time")


def run(cmd, cwd, env=None):
    """stdout of `cmd`; a failure ends the script with one line naming the command."""
    p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        last = (p.stderr.strip().splitlines() or ["no message"])[-1]
        sys.exit(f"bench-compare: '{' '.join(cmd[:3])} ...' failed in {cwd}: {last}")
    return p.stdout


def executables(tree, target_dir):
    """The bench executables of `tree`, built into `target_dir`."""
    env = dict(os.environ, CARGO_TARGET_DIR=target_dir)
    out = {}
    for package, _ in BENCHES:
        messages = run(["cargo", "bench", "--no-run", "--quiet", "-p", package, "--bench",
                        "throughput", "--message-format=json"], tree, env)
        for line in messages.splitlines():
            m = json.loads(line)
            if m.get("reason") == "compiler-artifact" and m.get("executable") and \
                    m["target"]["name"] == "throughput" and m["package_id"].find(package) >= 0:
                out[package] = m["executable"]
        if package not in out:
            sys.exit(f"bench-compare: no throughput bench built for {package} in {tree}")
    return out


def baseline_tree(rev):
    sha = run(["git", "rev-parse", "--verify", f"{rev}^{{commit}}"], ROOT).strip()
    tree = os.path.join(ROOT, "target", "bench-base", sha[:12])
    if not os.path.isdir(tree):
        run(["git", "worktree", "add", "--detach", tree, sha], ROOT)
    return sha, tree


def figures(exe, args):
    return [float(x) for x in FIGURE.findall(run([exe] + args, ROOT))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rev", nargs="?", default="HEAD")
    ap.add_argument("--reps", type=int, default=5)
    a = ap.parse_args()
    sha, tree = baseline_tree(a.rev)
    base = executables(tree, os.path.join(tree, "target"))
    new = executables(ROOT, os.path.join(ROOT, "target"))
    # The figures in the order each revision's bench prints them: MotorCar's first is its
    # default integrator set-up, the second its bench's baseline set-up.
    names = {"fmu-motor": ["TractionMotor"],
             "fmu-vehicle": ["MotorCar default integrator", "MotorCar bench baseline integrator"]}
    samples = {}  # (name, which) -> list
    for _ in range(a.reps):
        for package, args in BENCHES:
            for which, exe in (("base", base[package]), ("new", new[package])):
                for name, x in zip(names[package], figures(exe, args)):
                    samples.setdefault((name, which), []).append(x)
    dirty = run(["git", "status", "--porcelain", "--untracked-files=no"], ROOT).strip()
    head = run(["git", "rev-parse", "--short=12", "HEAD"], ROOT).strip()
    print(f"bench-compare: this tree (HEAD {head}{', with changes' if dirty else ''}) against "
          f"{a.rev} ({sha[:12]}), median of {a.reps} interleaved runs each")
    for package, _ in BENCHES:
        for name in names[package]:
            b = statistics.median(samples[(name, "base")])
            n = statistics.median(samples[(name, "new")])
            print(f"{name}: {n:.1f} x real time against {b:.1f} x real time: ratio {n / b:.2f}")


if __name__ == "__main__":
    main()
