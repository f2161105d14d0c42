"""`shadergrade watch` (issue 29, point 1): a save is graded again with everything warm; a compile
error shows at once with its line; a shader that hangs leaves the watcher alive; Ctrl-C leaves no
process behind; the page of `--out` reloads itself in the browser when a newer grade is written."""

from __future__ import annotations

import os
import queue
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from conftest import ROOT, SUBMISSIONS, browse, edited_phong
from shadergrade import watch


def test_a_save_in_place_or_by_rename_is_one_change_once_the_files_stand_still(tmp_path):
    (tmp_path / "phong.frag").write_text("a")
    seen = watch.changes(tmp_path, poll_s=0.005, settle_s=0.02)
    next(seen)  # the first grade, at the start
    got = queue.Queue()
    threading.Thread(target=lambda: [got.put(t) for t in seen], daemon=True).start()
    time.sleep(0.05)
    (tmp_path / "phong.frag").write_text("bb")  # in place: a new size and mtime
    assert isinstance(got.get(timeout=2), float)
    tmp = tmp_path / ".phong.frag.swp"
    tmp.write_text("bb")  # the same bytes, by rename (as many editors save): a new inode
    os.replace(tmp, tmp_path / "phong.frag")
    assert isinstance(got.get(timeout=2), float)
    with pytest.raises(queue.Empty):
        got.get(timeout=0.2)  # nothing changed since: no grade


def test_the_snapshot_looks_one_folder_down_and_skips_hidden_files_and_the_page(tmp_path):
    (tmp_path / "upload").mkdir()
    (tmp_path / "upload" / "phong.vert").write_text("x")
    (tmp_path / ".git").mkdir()
    (tmp_path / ".git" / "index").write_text("y")
    (tmp_path / "pictures").mkdir()  # `watch . --out pictures`: its own writes are no save
    (tmp_path / "pictures" / "index.html").write_text("z")
    assert [name for name, *_ in watch.snapshot(tmp_path, tmp_path / "pictures")] == ["upload/phong.vert"]


class Watcher:
    """`shadergrade watch` as a student runs it, its output read line by line."""

    def __init__(self, folder: Path, *args: str) -> None:
        # Ctrl-C as a student's terminal delivers it: a suite started as a background job of a
        # script has SIGINT ignored, which every child inherits and Python then leaves ignored
        # (POSIX shells ignore it for `cmd &` without job control), and the watch would never stop
        self.proc = subprocess.Popen([sys.executable, "-m", "shadergrade", "watch", str(folder), *args],
                                     cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     env={**os.environ, "NO_COLOR": "1"},
                                     preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        self.lines: queue.Queue[str] = queue.Queue()
        self.text = ""
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self.lines.put(line)

    def until(self, pattern: str, timeout: float = 120) -> str:
        """The output since the last call, up to a line matching `pattern`."""
        out, end = [], time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                line = self.lines.get(timeout=0.2)
            except queue.Empty:
                assert self.proc.poll() is None, "".join(out)
                continue
            out.append(line)
            if re.search(pattern, line):
                self.text = "".join(out)
                return self.text
        raise AssertionError(f"no {pattern!r} in:\n{''.join(out)}")


def descendants(pid: int) -> set[int]:
    found, todo = set(), [pid]
    while todo:
        p = todo.pop()
        for child in Path("/proc").glob("[0-9]*"):
            try:
                if int((child / "stat").read_text().rsplit(")", 1)[1].split()[1]) == p:
                    found.add(int(child.name))
                    todo.append(int(child.name))
            except (OSError, ValueError, IndexError):
                pass
    return found


def put(folder: Path, fixture: str) -> None:
    for f in (SUBMISSIONS / fixture).iterdir():
        tmp = folder / f".{f.name}.tmp"
        shutil.copy(f, tmp)
        os.replace(tmp, folder / f.name)  # saved whole, as an editor saves


@pytest.mark.usefixtures("session")
@pytest.mark.subprocess
def test_watch_grades_each_save_survives_a_hang_and_ctrl_c_leaves_no_process(tmp_path):
    course = edited_phong(tmp_path / "course")
    yaml = course / "assignment.yaml"
    yaml.write_text(yaml.read_text() + "case_timeout_s: 0.5\n")  # the hang: a short limit keeps the test short
    folder = tmp_path / "repo"
    shutil.copytree(ROOT / "student_template", folder)
    w = Watcher(folder, "--assignment", str(course), "--out", str(tmp_path / "page"))
    try:
        assert "specular term missing" in w.until(r"^watch: grade 1: 48/80 points")
        server = descendants(w.proc.pid)
        assert server  # the render server, kept for the next grade
        put(folder, "correct_gl120")
        w.until(r"^watch: grade 2: 80/80 points")
        put(folder, "compile_error_vec4_to_vec3")
        broken = w.until(r"^watch: grade 3: 0/80 points")
        assert re.search(r"phong\.vert:\d+: ", broken), broken  # at its file and line
        put(folder, "infinite_loop")
        hung = w.until(r"^watch: grade 4: 0/80 points")
        assert "stopped after 0.5 s" in hung
        put(folder, "correct_gl120")
        w.until(r"^watch: grade 5: 80/80 points")  # alive, and grading again
        stamp, end = tmp_path / "page" / "stamp.js", time.monotonic() + 30  # the page follows the terminal
        while stamp.read_text() != "window.shadergradeStamp = 5;\n" and time.monotonic() < end:
            time.sleep(0.05)
        assert stamp.read_text() == "window.shadergradeStamp = 5;\n"
        everyone = descendants(w.proc.pid)
        w.proc.send_signal(signal.SIGINT)
        assert w.proc.wait(timeout=30) == 0
        assert "watch: stopped" in w.until(r"watch: stopped", timeout=5)
        time.sleep(0.2)
        assert not [p for p in everyone if Path(f"/proc/{p}").exists()
                    and "Z" not in (Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0])]
    finally:
        if w.proc.poll() is None:
            w.proc.kill()
            w.proc.wait(timeout=30)
        assert w.proc.stdout is not None
        w.proc.stdout.close()


@pytest.mark.usefixtures("session")
@pytest.mark.subprocess
def test_the_watched_page_reloads_itself_when_a_newer_grade_is_written(chromium, tmp_path):
    out = tmp_path / "page"
    subprocess.run([sys.executable, "-m", "shadergrade", "grade", str(ROOT / "student_template"), "--out", str(out)],
                   cwd=ROOT, capture_output=True, timeout=300)
    import json

    from shadergrade.report import page
    from shadergrade.report.json_report import from_dict

    result = from_dict(json.loads((out / "result.json").read_text()))
    page.write(result, out, reload_stamp=3)
    # counts its loads; from the second on it stops the page's polling (watch would have written a
    # page of the newer grade, which this test does not), so that the browser can finish
    loads_probe = ('var n = +(sessionStorage.getItem("loads") || 0) + 1; sessionStorage.setItem("loads", n);'
                   'if (n > 1) { document.head.appendChild = function (x) { return x; }; }'
                   'report({loads: n});')
    (out / "stamp.js").write_text(watch.stamp_script(3))
    assert browse(chromium, out / "index.html", tmp_path / "same", loads_probe)["loads"] == 1  # the same grade
    (out / "stamp.js").write_text(watch.stamp_script(4))
    assert browse(chromium, out / "index.html", tmp_path / "newer", loads_probe)["loads"] >= 2  # a newer one
