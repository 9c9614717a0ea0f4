#!/usr/bin/env python3
"""Snapshot of what the CLI prints and writes: every subcommand in text, JSON and CSV and with --out.

    tools/scripts/cli_snapshot.py KUKA_KDL OUT_DIR

For each case of CASES, OUT_DIR/NN-name/ gets `exit`, `stdout`, `stderr` (of its last command) and the
files its commands wrote (plots left out). A refactoring that keeps the behaviour keeps the snapshot:
compare two with `diff -r` (docs/architecture.md, "Refactoring without changing behaviour"). The runs
are deterministic (one thread where the output names the thread count; no clock in any output).
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

HOME = "0,-90,90,0,0,0"
CASES = [
    ("fk-text", "fk kr16ks --joints 10,-80,100,20,30,40 --deg"),
    ("fk-json", "fk kr6 --joints 0.1,-1.2,1.5,0.2,0.3,0.4 --json"),
    ("ik-text", "ik kr16ks --tip flange --pose 1088,0,1320,0,30,0"),
    ("ik-json-all", "ik kr16ks --tip flange --pose 1088,0,1320,0,30,0 --all --json"),
    ("ik-kr6-json", "ik kr6 --xyz-rpy 0.5,0.1,0.9,0,1.2,0 --json"),
    ("ik-batch-csv", "ik kr16ks --batch targets.txt --pose-format kuka --threads 1"),
    ("ik-batch-json", "ik kr16ks --batch targets.txt --pose-format kuka --all --json --threads 1"),
    ("ik-batch-out", "ik kr16ks --batch frames.txt --json --threads 1 --out out/res.jsonl"),
    ("ik-bad", "ik kr16ks --pose 1,2,3"),
    ("dynamics-text", f"dynamics kr6 --joints {HOME} --deg"),
    ("dynamics-json", "dynamics kr16ks --joints 0.1,-1.2,1.5,0.2,0.3,0.4 --qd 0.1,0.2,0.3,0.4,0.5,0.6 --json"),
    ("inertia-text", "inertia kr6"),
    ("inertia-check", "inertia kr16ks --check"),
    ("validate-text", "validate kr16ks"),
    ("validate-json", "validate kr6 --json"),
    ("validate-broken", "validate broken.urdf --json"),
    ("weld-text", "weld --no-plot"),
    ("weld-json", "weld --no-plot --json"),
    ("weld-out", "weld --no-plot --out out/weld"),
    ("reach-out", "reach kr16ks --resolution 0.25 --orientations 6 --turns 1 --threads 1 --no-plot --out out/reach"),
    ("reach-collisions", "reach kr16ks --resolution 0.25 --orientations 6 --turns 1 --threads 1 --collisions "
                         "--floor -0.3 --no-plot --out out/reach"),
    ("collisions-text", "collisions kr16ks --joints 0,30,120,0,0,0 --deg"),
    ("collisions-srdf-json", "collisions kr16ks --samples 500 --threads 1 --srdf out/kr16ks.srdf --json"),
    ("trajectory-out", "trajectory kr6 --out out/trajectory"),
    ("trajectory-json", "trajectory kr6 --json --out out/t"),
    ("view-model", "view kr6 --out out/kr6.html"),
    ("view-weld", "weld --no-plot --out out/w && view kr16ks --weld out/w --out out/w.html"),
    ("view-trajectory", "trajectory kr6 --out out/t && view kr6 --trajectory out/t --out out/t.html"),
]
TARGETS = "1088,0,1320,0,30,0\n900,200,1100,10,20,30\n3000,0,0,0,0,0\n"
FRAMES = "1 0 0 1.0 0 1 0 0.1 0 0 1 1.2 0 0 0 1\n0 0 1 0.9 0 1 0 0 -1 0 0 1.3 0 0 0 1\n"
BROKEN = "<robot name='b'><link name='a'/><joint name='j' type='revolute'><parent link='a'/><child link='c'/></joint></robot>\n"


def scrub(data, work, cli):
    """The work folder's and the build's names and the wall-clock times of progress lines ("in 0.1 s")
    made constant."""
    data = data.replace(str(work).encode(), b"WORK").replace(os.path.dirname(cli).encode(), b"BUILD")
    return re.sub(rb"solved in [0-9.]+ s", b"solved in T s", data)


def run_case(cli, work, dest, args):
    out = work / "out"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir()
    for command in args.split(" && "):  # the last command's exit and output are kept
        r = subprocess.run([cli, *command.split()], cwd=work, capture_output=True, stdin=subprocess.DEVNULL,
                           timeout=600)
    dest.mkdir(parents=True)
    (dest / "args").write_text(args + "\n")
    (dest / "exit").write_text(f"{r.returncode}\n")
    (dest / "stdout").write_bytes(scrub(r.stdout, work, cli))
    (dest / "stderr").write_bytes(scrub(r.stderr, work, cli))
    for f in sorted(out.rglob("*")):
        if f.is_file() and f.suffix not in (".png", ".svg"):
            target = dest / "files" / f.relative_to(out)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(scrub(f.read_bytes(), work, cli))


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    cli, dest = os.path.abspath(argv[1]), pathlib.Path(argv[2])
    if dest.exists():
        print(f"{dest}: exists; give a new folder", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="kuka_kdl_snapshot_") as tmp:
        work = pathlib.Path(tmp)
        (work / "targets.txt").write_text(TARGETS)
        (work / "frames.txt").write_text(FRAMES)
        (work / "broken.urdf").write_text(BROKEN)
        for i, (name, args) in enumerate(CASES):
            run_case(cli, work, dest / f"{i:02d}-{name}", args)
    print(f"{len(CASES)} cases in {dest}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
