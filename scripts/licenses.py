#!/usr/bin/env python3
"""Collects the licence texts of everything linked into one FMU's binaries, for the FMU's
documentation/licenses/ folder.

    scripts/licenses.py --package fmu-motor --output DIR [--platform linux64] [--platform win64]

What is linked, per platform:
- the crates the package's library depends on through normal dependencies, resolved by
  `cargo metadata` for that platform's target (proc-macro crates and their dependencies run
  at build time only and are not linked); the workspace's own crates are under the
  repository's LICENSE-MIT / LICENSE-APACHE;
- Rust's standard library (its own crates' notices are in the toolchain's
  COPYRIGHT-library.html; on win64 it is Debian's rust-web-src, whose copyright file
  covers it);
- on win64, the MinGW-w64 runtime and libgcc, linked statically (Debian's copyright files
  of mingw-w64-x86-64-dev and gcc-mingw-w64-base: winpthreads and the CRT start-up code
  are under permissive licences, libgcc under the GCC Runtime Library Exception).

Writes DIR/README.txt (one line per component: name, version, licence, platforms, files) and
DIR/<component>/<file> for each licence text.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

TARGETS = {"linux64": "x86_64-unknown-linux-gnu", "win64": "x86_64-pc-windows-gnu"}
LICENSE_PREFIXES = ("LICENSE", "LICENCE", "COPYING", "UNLICENSE", "NOTICE", "COPYRIGHT")
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fail(message):
    sys.exit(f"licenses.py: {message}")


def linked_crates(package, target):
    """(package record, is workspace member) for every crate linked into `package`'s lib."""
    out = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--filter-platform", target],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    meta = json.loads(out)
    packages = {p["id"]: p for p in meta["packages"]}
    nodes = {n["id"]: n for n in meta["resolve"]["nodes"]}
    members = set(meta["workspace_members"])
    start = [i for i, p in packages.items() if p["name"] == package and i in members]
    if not start:
        fail(f"no workspace package '{package}'")
    seen, stack = set(), start[:]
    while stack:
        i = stack.pop()
        if i in seen:
            continue
        seen.add(i)
        for dep in nodes[i]["deps"]:
            normal = any(k["kind"] is None for k in dep["dep_kinds"])
            proc_macro = any(
                "proc-macro" in t["kind"] for t in packages[dep["pkg"]]["targets"]
            )
            if normal and not proc_macro:
                stack.append(dep["pkg"])
    return [(packages[i], i in members) for i in sorted(seen, key=lambda i: packages[i]["name"])]


def licence_files(directory):
    files = sorted(
        f for f in os.listdir(directory)
        if f.upper().startswith(LICENSE_PREFIXES) and os.path.isfile(os.path.join(directory, f))
    )
    # A file that only names the licence (typenum's LICENSE: "MIT OR Apache-2.0") is not a
    # licence text: dropped where the full texts are beside it.
    full = [f for f in files if os.path.getsize(os.path.join(directory, f)) >= 100]
    return full or files


def sysroot_doc():
    sysroot = subprocess.run(
        ["rustc", "--print", "sysroot"], check=True, capture_output=True, text=True
    ).stdout.strip()
    return os.path.join(sysroot, "share", "doc", "rust")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--package", required=True)
    ap.add_argument("--output", required=True)
    ap.add_argument("--platform", action="append", choices=sorted(TARGETS), required=True)
    a = ap.parse_args()

    # folder -> {name, version, licence, platforms, files: [(name in folder, source path)]}
    components = {}

    def add(folder, name, version, licence, platform, files):
        c = components.setdefault(folder, {"name": name, "version": version, "licence": licence,
                                           "platforms": set(), "files": files})
        c["platforms"].add(platform)

    for platform in a.platform:
        for p, member in linked_crates(a.package, TARGETS[platform]):
            if member:
                add("traction-drive-fmu", "traction-drive-fmu (" + a.package + ", fmi-core, fmi2, fmi3)",
                    p["version"], p["license"], platform, [(f, os.path.join(ROOT, f)) for f in ("LICENSE-MIT", "LICENSE-APACHE")])
                continue
            d = os.path.dirname(p["manifest_path"])
            files = [(f, os.path.join(d, f)) for f in licence_files(d)]
            if p.get("license_file"):
                files.append((os.path.basename(p["license_file"]), os.path.join(d, p["license_file"])))
            if not files:
                fail(f"{p['name']} {p['version']} ships no licence file")
            add(p["name"], p["name"], p["version"], p["license"] or "see files", platform, files)
        if platform == "linux64":
            doc = sysroot_doc()
            texts = [("COPYRIGHT-library.html", os.path.join(doc, "COPYRIGHT-library.html"))]
            texts += [(f, os.path.join(doc, "licenses", f)) for f in ("Apache-2.0.txt", "MIT.txt")]
            version = subprocess.run(["rustc", "--version"], check=True, capture_output=True,
                                     text=True).stdout.split()[1]
            add("rust-std", "Rust standard library", version, "MIT OR Apache-2.0 (and its crates' notices)", platform, texts)
        else:
            add("rust-std-win64", "Rust standard library (Debian rust-web-src)", "1.96", "MIT OR Apache-2.0 (and its crates' notices)",
                platform, [("copyright", "/usr/share/doc/rust-web-src/copyright")])
            add("mingw-w64", "MinGW-w64 runtime (winpthreads, CRT start-up)",
                "Debian mingw-w64-x86-64-dev",
                "winpthreads: expat (MIT); CRT start-up: ZPL-2.1 and public domain (the file says which part)", platform,
                [("copyright", "/usr/share/doc/mingw-w64-x86-64-dev/copyright")])
            add("libgcc", "libgcc (GCC Runtime Library Exception 3.1)", "Debian gcc-mingw-w64",
                "GPL-3.0-or-later WITH GCC-exception-3.1", platform,
                [("copyright", "/usr/share/doc/gcc-mingw-w64-base/copyright")])

    if os.path.isdir(a.output):
        shutil.rmtree(a.output)
    os.makedirs(a.output)
    lines = [
        f"Licences of what is linked into the binaries of this FMU ({a.package}), per platform.",
        "Generated by scripts/licenses.py from cargo metadata and the toolchains' own files.",
        "",
    ]
    for folder, c in sorted(components.items()):
        name = c["name"]
        os.makedirs(os.path.join(a.output, folder), exist_ok=True)
        for dest, src in c["files"]:
            if not os.path.isfile(src):
                fail(f"{name}: licence file {src} is missing")
            shutil.copyfile(src, os.path.join(a.output, folder, dest))
        files = ", ".join(f"{folder}/{d}" for d, _ in c["files"])
        lines.append(f"{name} {c['version']}: {c['licence']} [{', '.join(sorted(c['platforms']))}] {files}")
    with open(os.path.join(a.output, "README.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
