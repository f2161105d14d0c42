"""Peak memory of a batch's processes, for classes of two sizes (flat in N is the target).

Runs `shadergrade batch --jobs 2` on N synthetic students (benchmarks/batch.py's mix, each with a
comment of its own) and watches every process the batch starts, through /proc: the parent, its
workers and their render servers. Prints each kind's peak resident memory (VmHWM).

    .venv/bin/python benchmarks/memory.py [-n 50 500] [--assignment phong]

--assignment grades a class of that shipped assignment's framework (batch.mix_for).

Target: under 200 MB a worker and a render server, the same for 500 students as for 50.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from batch import ROOT, make_class, mix_for  # noqa: E402


def _status(pid: int) -> dict[str, str]:
    try:
        lines = Path(f"/proc/{pid}/status").read_text().splitlines()
    except OSError:
        return {}
    return dict(line.split(":\t", 1) for line in lines if ":\t" in line)


def descendants(root: int) -> list[int]:
    parents = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            ppid = _status(int(d.name)).get("PPid")
            if ppid:
                parents[int(d.name)] = int(ppid)
    out, frontier = [], [root]
    while frontier:
        p = frontier.pop()
        kids = [c for c, pp in parents.items() if pp == p]
        out += kids
        frontier += kids
    return out


def watch(n: int, work: Path, assignment: str) -> dict[str, float]:
    """Peak MB by kind of process: batch (the parent), worker, render server."""
    classroom = make_class(n, work / f"class{n}", mix_for(assignment))
    env = {**os.environ, "SHADERGRADE_CACHE": str(work / "cache")}
    proc = subprocess.Popen([sys.executable, "-m", "shadergrade", "batch", str(classroom), "--assignment", assignment,
                             "--out", str(work / f"out{n}"), "--jobs", "2", "--no-images"], cwd=ROOT, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    peak: dict[int, float] = {}
    depth: dict[int, int] = {proc.pid: 0}
    while proc.poll() is None:
        for pid in [proc.pid, *descendants(proc.pid)]:
            hwm = _status(pid).get("VmHWM", "0 kB").split()[0]
            peak[pid] = max(peak.get(pid, 0.0), int(hwm) / 1024)
            if pid not in depth:
                ppid = int(_status(pid).get("PPid", "0"))
                depth[pid] = depth.get(ppid, 0) + 1
        time.sleep(0.1)
    kinds: dict[str, float] = {}
    for pid, mb in peak.items():
        kind = {0: "batch", 1: "worker"}.get(depth.get(pid, 2), "render server")
        kinds[kind] = max(kinds.get(kind, 0.0), mb)
    return kinds


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("-n", type=int, nargs="+", default=[50, 500])
    ap.add_argument("--assignment", default="phong")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="sg-mem-bench-") as tmp:
        work = Path(tmp)
        watch(10, work, args.assignment)  # the cache
        for n in args.n:
            kinds = watch(n, work, args.assignment)
            print(f"{n:4d} students: " + ", ".join(f"{k} {mb:.0f} MB" for k, mb in sorted(kinds.items())))
    print("target: worker and render server under 200 MB, flat in N")


if __name__ == "__main__":
    main()
