"""`shadergrade watch`: from a save to the new result on the terminal (issue 29, target < 0.5 s).

For the template (failing: diagnosis runs) and a passing submission, the real CLI watches a copy
of the folder. Each round saves the fragment shader with a new last comment, as an editor saves
(a new file renamed over the old: a program new to the driver, so it is compiled, as after a
real edit), and times from the save to the line `watch: grade N` that reports that grade. Prints
the median over the rounds and its ratio to 0.5 s. Run it as
    .venv/bin/python benchmarks/watch.py [--rounds 11] [--assignment phong]

On another shipped assignment, the template is the one it ships and the passing submission a
fixture, as benchmarks/grade_one.py finds them.
"""

from __future__ import annotations

import argparse
import os
import queue
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FOLDERS = {"template": ROOT / "student_template", "passing": ROOT / "tests" / "fixtures" / "submissions" /
           "correct_gl120"}
TARGET_S = 0.5


def save_to_result(folder: Path, rounds: int, *, page: bool = False, assignment: str = "phong") -> list[float]:
    with tempfile.TemporaryDirectory(prefix="sg-watch-") as tmp:
        return _save_to_result(folder, rounds, Path(tmp) / "repo", page=page, assignment=assignment)


def _fragment(folder: Path, assignment: str) -> str:
    """The name of the fragment shader the assignment finds in the folder."""
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    return load_submission(folder, load_assignment(assignment).spec.files).fragment.file


def _save_to_result(folder: Path, rounds: int, work: Path, *, page: bool, assignment: str) -> list[float]:
    shutil.copytree(folder, work)
    out = ["--out", str(work.parent / "page")] if page else []
    proc = subprocess.Popen([sys.executable, "-m", "shadergrade", "watch", str(work), "--assignment", assignment, *out],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env={**os.environ, "NO_COLOR": "1"})
    lines: queue.Queue[tuple[float, str]] = queue.Queue()

    def read() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.put((time.perf_counter(), line))

    threading.Thread(target=read, daemon=True).start()

    def until(n: int) -> float:
        while True:
            at, line = lines.get(timeout=120)
            if line.startswith(f"watch: grade {n}:"):
                break
        if not page:
            return at
        stamp = work.parent / "page" / "stamp.js"  # the page: written once stamp.js names grade n
        while True:
            try:
                if stamp.read_text() == f"window.shadergradeStamp = {n};\n":
                    return time.perf_counter()
            except OSError:
                pass
            time.sleep(0.002)

    try:
        until(1)  # the first grade: start-up, cold references
        frag = work / _fragment(work, assignment)
        text = frag.read_text()
        times = []
        for n in range(2, rounds + 3):  # one more than measured: the first edit warms what only edits use
            time.sleep(0.3)  # a student's pause between saves
            tmp = work / f".{frag.name}.tmp"
            tmp.write_text(f"{text}// edit {n}\n")
            t0 = time.perf_counter()
            os.replace(tmp, frag)
            times.append(until(n) - t0)
        return times[1:]
    finally:
        proc.send_signal(2)  # Ctrl-C
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:  # said, and none left behind (its render server goes with it)
            proc.kill()
            raise


def main() -> None:
    # Run in the background of a script (`cmd &`, nohup), this process has SIGINT ignored, which its
    # children inherit and Python then leaves ignored: the watcher would never see the Ctrl-C sent
    # below and would outlive the run. A handler of our own is reset to the default in a child.
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=11)
    ap.add_argument("--assignment", default="phong")
    args = ap.parse_args()
    folders = FOLDERS
    if args.assignment != "phong":
        sys.path.insert(0, str(ROOT / "benchmarks"))
        from grade_one import submissions

        passing, failing = submissions(args.assignment)
        folders = {"template": failing, "passing": passing}
        print(f"{args.assignment}: template {failing.relative_to(ROOT)}, passing {passing.relative_to(ROOT)}")
    for name, folder, page in (*((n, f, False) for n, f in folders.items()), ("template, --out page", folders[
            "template"], True)):
        times = save_to_result(folder, args.rounds, page=page, assignment=args.assignment)
        median = statistics.median(times)
        # with --out: until stamp.js names the grade (the page and its pictures are written before it);
        # the open page then reloads at its next look at stamp.js, every 0.2 s (0.1 s later on average)
        print(f"{name}: save to result, median {median * 1000:.0f} ms over {len(times)} saves "
              f"(min {min(times) * 1000:.0f}, max {max(times) * 1000:.0f}); "
              f"median / {TARGET_S} s = {median / TARGET_S:.2f}")


if __name__ == "__main__":
    main()
