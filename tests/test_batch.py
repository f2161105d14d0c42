"""Grading a class: the LMS layouts, untrusted archives, crash-safe resume, escaping, shards."""

from __future__ import annotations

import csv
import io
import json
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT, SUBMISSIONS, process_alive
from shadergrade.batch.intake import discover, extract_zip

pytestmark = pytest.mark.usefixtures("session")


def shadergrade(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([sys.executable, "-m", "shadergrade", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=600)
    assert "Traceback" not in proc.stdout + proc.stderr, proc.stderr
    return proc


def zip_of(fixture: str, path: Path) -> Path:
    with zipfile.ZipFile(path, "w") as z:
        for f in (SUBMISSIONS / fixture).iterdir():
            z.write(f, f"{fixture}/{f.name}")  # zipped as a folder, as students do
    return path


def a_class(root: Path) -> Path:
    """Six students in the three layouts an LMS download comes in."""
    root.mkdir(parents=True)
    for fixture in ("correct_gl120", "reflect_sign_flipped", "compile_error_vec4_to_vec3"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    zip_of("shininess_ignored", root / "zipped_student.zip")
    for f in (SUBMISSIONS / "ambient_times_ndotl").iterdir():
        shutil.copy(f, root / f"doejane_12345_67890_{f.name}")
    for f in (SUBMISSIONS / "blinn_instead_of_phong").iterdir():
        shutil.copy(f, root / f"roesam_LATE_22222_33333_{f.name}")
    return root


def copies(fixture: str, n: int, root: Path) -> Path:
    """A class of n students who all handed in the same fixture, each with a comment of their own (so
    that each is graded: byte-identical submissions are graded once)."""
    for i in range(n):
        shutil.copytree(SUBMISSIONS / fixture, root / f"student{i:02d}")
        for f in (root / f"student{i:02d}").iterdir():
            f.write_text(f.read_text() + f"// student {i}\n")
    return root


def test_byte_identical_submissions_are_graded_once_and_marked_in_the_jsonl(tmp_path):
    root = tmp_path / "class"
    for name, fixture in (("alice", "reflect_sign_flipped"), ("bob", "reflect_sign_flipped"),
                          ("carol", "correct_gl120"), ("dave", "reflect_sign_flipped")):
        shutil.copytree(SUBMISSIONS / fixture, root / name)
    (root / "dave" / "phong.frag").write_text((root / "dave" / "phong.frag").read_text() + "// mine\n")
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "2", "--no-images").returncode == 0
    rows = {r["student"]: r for r in map(json.loads, (out / "results.jsonl").read_text().splitlines())}
    assert set(rows) == {"alice", "bob", "carol", "dave"}
    assert rows["bob"]["same_as"] == "alice" and all("same_as" not in rows[s] for s in ("alice", "carol", "dave"))
    alice, bob = rows["alice"]["result"], rows["bob"]["result"]
    assert bob["submission"].endswith("bob") and alice["submission"].endswith("alice")
    assert {**bob, "submission": "", "elapsed_s": 0} == {**alice, "submission": "", "elapsed_s": 0}
    assert grades(out)["bob"] == {**grades(out)["alice"], "student": "bob", "source": "bob/"}
    # a comment of one's own is another submission: graded, the same score
    assert rows["dave"]["result"]["score"] == alice["score"]
    import jsonschema

    from shadergrade.report import schema

    for row in rows.values():  # the mark is part of the published shape
        jsonschema.Draft202012Validator(schema.shipped("shadergrade.batch/1")).validate(row)


def grades(out: Path) -> dict[str, dict[str, str]]:
    return {row["student"]: row for row in csv.DictReader(io.StringIO((out / "grades.csv").read_text()))}


def test_a_batch_grades_every_layout_and_writes_csv_html_and_jsonl(tmp_path):
    out = tmp_path / "report"
    proc = shadergrade("batch", str(a_class(tmp_path / "class")), "--out", str(out), "--jobs", "2")
    assert proc.returncode == 0, proc.stderr
    g = grades(out)
    assert set(g) == {"correct_gl120", "reflect_sign_flipped", "compile_error_vec4_to_vec3", "zipped_student",
                      "doejane_12345", "roesam_22222"}  # Canvas students by their user id
    assert g["correct_gl120"]["percent"] == "100.0" and g["correct_gl120"]["passed"] == "True"
    assert g["compile_error_vec4_to_vec3"]["status"] == "error" and g["compile_error_vec4_to_vec3"]["points"] == "0"
    assert float(g["zipped_student"]["percent"]) > 0 and float(g["doejane_12345"]["percent"]) > 0
    assert "01-sphere-front" in g["roesam_22222"]
    assert g["zipped_student"]["source"] == "zipped_student.zip" and g["correct_gl120"]["source"] == "correct_gl120/"
    lines = (out / "results.jsonl").read_text().splitlines()
    assert len(lines) == 6 and all(json.loads(x)["schema"] == "shadergrade.batch/1" for x in lines)
    html = (out / "index.html").read_text()
    assert "reflect() with the wrong sign" in html and 'id="students"' in html
    for src in [p.split('"')[0] for p in html.split('<img src="')[1:]]:
        assert (out / src).is_file(), src  # every image resolves, relative to the report
    # stderr is a pipe here, as in CI: plain progress lines, no bar of carriage returns
    progress = [line for line in proc.stderr.splitlines() if line.startswith("graded ")]
    assert progress[-1].startswith("graded 6/6 (100 %) in ") and "\r" not in proc.stderr
    # the class's fingerprints, made while the students were graded, are the class's
    from shadergrade.assignment import load_assignment
    from shadergrade.batch import similarity

    entries, _ = discover(tmp_path / "class", tmp_path / "work")
    students, reference, template = similarity.class_prints([(e.student, e.folder) for e in entries],
                                                            load_assignment("phong"))
    assert similarity.read(out / "similarity.json") == (students, reference, template) and len(students) == 6


def test_the_parents_aside_work_gives_its_result_or_its_error_and_a_broken_template_is_left_to_the_report(
        monkeypatch, tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.batch import report, run, similarity

    a = load_assignment("phong")
    entries = [("ana", SUBMISSIONS / "correct_gl120"), ("ben", None)]
    report.template.cache_clear()
    assert run._Aside(entries, a).result() == similarity.class_prints(entries, a)
    assert report.template.cache_info().currsize == 1  # compiled beside the grading, used by the report

    def fails(*_):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(similarity, "class_prints", fails)
    with pytest.raises(OSError, match="Input/output"):
        run._Aside(entries, a).result()
    monkeypatch.undo()
    report.template.cache_clear()
    monkeypatch.setattr(report, "template", fails)
    assert run._Aside(entries, a).result()[0].keys() == {"ana"}


def test_on_a_terminal_the_batch_shows_a_progress_bar_with_an_eta(tmp_path):
    import pty

    root = tmp_path / "class"
    for name, fixture in (("[bold red]mallory[/]", "correct_gl120"), ("bob", "reflect_sign_flipped")):
        shutil.copytree(SUBMISSIONS / fixture, root / name)
    master, slave = pty.openpty()
    proc = subprocess.Popen([sys.executable, "-m", "shadergrade", "batch", str(root), "--out", str(tmp_path / "out"),
                             "--jobs", "1", "--no-images"], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=slave,
                            env={**os.environ, "COLUMNS": "160", "TERM": "xterm"})
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 65536)
        except OSError:  # EIO: every process holding the terminal has exited
            break
        if not data:
            break
        chunks.append(data)
    os.close(master)
    assert proc.wait(timeout=600) == 0
    import re

    screen = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", b"".join(chunks).decode("utf-8", "replace"))
    assert "grading" in screen and "2/2" in screen and "eta" in screen, screen
    assert "━" in screen  # the bar itself
    assert "bold_red_mallory" in screen  # the student id as intake cleaned it, shown as text


def evil_zip(path: Path, kind: str) -> Path:
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("phong.vert", "void main() {}")
        if kind == "dotdot":
            z.writestr("../../escaped.frag", "x")
        elif kind == "absolute":
            z.writestr("/tmp/absolute-escape.frag", "x")
        elif kind == "symlink":
            info = zipfile.ZipInfo("phong.frag")
            info.external_attr = (stat.S_IFLNK | 0o777) << 16
            z.writestr(info, "/etc/passwd")
        elif kind == "bomb":
            z.writestr("phong.frag", "0" * (30 * 1024 * 1024), compress_type=zipfile.ZIP_DEFLATED)
    return path


@pytest.mark.parametrize("kind, message", [("dotdot", "outside its folder"), ("absolute", "outside its folder"),
                                           ("symlink", "link"), ("bomb", "MB")])
def test_unsafe_zips_are_refused_with_a_reason_and_nothing_escapes(tmp_path, kind, message):
    target = tmp_path / "work" / "student"
    problem, _ = extract_zip(evil_zip(tmp_path / "s.zip", kind), target)
    assert message in problem
    assert not (tmp_path / "escaped.frag").exists() and not (tmp_path / "work" / "escaped.frag").exists()
    assert not Path("/tmp/absolute-escape.frag").exists()
    assert not any(p.is_symlink() for p in target.rglob("*")) if target.exists() else True


def test_a_refused_zip_is_that_students_result_and_the_others_are_graded(tmp_path):
    root = tmp_path / "class"
    root.mkdir()
    evil_zip(root / "mallory.zip", "dotdot")
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "alice")
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images").returncode == 0
    rows = {json.loads(x)["student"]: json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()}
    assert rows["alice"]["result"]["score"] == 1.0
    mallory = rows["mallory"]["result"]
    assert mallory["score"] == 0 and "outside its folder" in mallory["errors"][0]["message"]


def test_student_text_is_escaped_in_every_field_of_the_html(tmp_path):
    root = tmp_path / "class"
    evil = root / "<script>alert(1)<script>"
    shutil.copytree(SUBMISSIONS / "compile_error_vec4_to_vec3", evil)
    vert = evil / "phong.vert"
    vert.write_text(vert.read_text().replace("varying vec3 lPos;", "varying vec3 lPos; // <script>alert(2)</script>"))
    other = root / "bob"
    shutil.copytree(SUBMISSIONS / "correct_gl120", other)
    (other / "phong.frag").rename(other / "<script>alert(3)<script>.frag")  # found by its extension
    frag = other / "<script>alert(3)<script>.frag"
    text = frag.read_text().replace("uniform float ks;", "uniform float ks;\nuniform vec4 scriptalert;")
    frag.write_text(text.replace("gl_FragColor = vec4((ambient + diffuse + specular).rgb, 1.0);",
                                 "gl_FragColor = vec4((ambient + diffuse + specular).rgb, 1.0) + scriptalert;"))
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "1").returncode == 0
    html = (out / "index.html").read_text()
    assert "<script>alert" not in html and html.count("<script>") == 1  # only the page's own sorting script
    assert "&lt;script&gt;alert(3)&lt;script&gt;.frag" in html  # the file name, in bob's warning
    assert "script_alert_1__script" in html  # the folder name, made a safe id


def test_resume_after_the_batch_is_killed_gives_the_same_results(tmp_path):
    root = a_class(tmp_path / "class")
    reference_out, out = tmp_path / "whole", tmp_path / "killed"
    assert shadergrade("batch", str(root), "--out", str(reference_out), "--jobs", "1").returncode == 0
    proc = subprocess.Popen([sys.executable, "-m", "shadergrade", "batch", str(root), "--out", str(out), "--jobs", "1"],
                            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    jsonl = out / "results.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not jsonl.exists() or len(jsonl.read_text().splitlines()) < 2):
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = len(jsonl.read_text().splitlines())
    assert 2 <= partial < 6
    resumed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--resume")
    assert resumed.returncode == 0 and f"({partial} already done)" in resumed.stdout
    assert grades(out) == grades(reference_out)


def processes_mentioning(text: str) -> list[int]:
    """Live processes whose command line holds `text`."""
    found = []
    for proc in Path("/proc").iterdir():
        try:
            if proc.name.isdigit() and text in (proc / "cmdline").read_bytes().decode(errors="replace") \
                    and process_alive(int(proc.name)):
                found.append(int(proc.name))
        except OSError:
            continue
    return found


def test_ctrl_c_stops_the_batch_at_once_keeps_what_is_done_and_says_how_to_resume(tmp_path):
    root = copies("reflect_sign_flipped", 12, tmp_path / "class")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "shadergrade", "batch", str(root), "--out", str(out), "--jobs", "2", "--no-images"]
    # a terminal's Ctrl-C: SIGINT to the whole process group (workers and render servers included)
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    jsonl = out / "results.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not jsonl.exists() or len(jsonl.read_text().splitlines()) < 2):
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    t0 = time.monotonic()
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and time.monotonic() - t0 < 10
    assert "Traceback" not in err and "--resume" in err, err
    saved = len(jsonl.read_text().splitlines())
    assert 2 <= saved < 12 and f"interrupted: {saved} of 12 students are graded and saved" in err
    deadline = time.monotonic() + 10  # no worker or render server left behind: they go, however long it takes
    while processes_mentioning(str(out)) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert processes_mentioning(str(out)) == []
    resumed = shadergrade(*cmd[3:], "--resume")
    assert resumed.returncode == 0 and len(jsonl.read_text().splitlines()) == 12


def test_report_rebuilds_html_and_csv_from_the_jsonl_alone(tmp_path):
    out = tmp_path / "out"
    shadergrade("batch", str(a_class(tmp_path / "class")), "--out", str(out), "--jobs", "2", "--no-images")
    html, csv_text = (out / "index.html").read_text(), (out / "grades.csv").read_text()
    rebuilt = tmp_path / "rebuilt"
    assert shadergrade("report", str(out / "results.jsonl"), "--out", str(rebuilt)).returncode == 0
    assert (rebuilt / "index.html").read_text() == html and (rebuilt / "grades.csv").read_text() == csv_text


def test_shards_split_the_class_and_merge_gives_the_unsharded_report(tmp_path):
    root = a_class(tmp_path / "class")
    whole = tmp_path / "whole"
    shadergrade("batch", str(root), "--out", str(whole), "--jobs", "2", "--no-images")
    parts = []
    for k in (1, 2, 3):
        part = tmp_path / f"shard{k}"
        assert shadergrade("batch", str(root), "--out", str(part), "--shard", f"{k}/3", "--jobs", "1",
                           "--no-images").returncode == 0
        parts.append(part)
    students = [set(grades(p)) for p in parts]
    assert sum(len(s) for s in students) == 6 and set().union(*students) == set(grades(whole))
    merged = tmp_path / "merged"
    assert shadergrade("merge", *map(str, parts), "--out", str(merged)).returncode == 0
    assert (merged / "grades.csv").read_text() == (whole / "grades.csv").read_text()
    twice = shadergrade("merge", *map(str, parts), str(parts[0]), "--out", str(tmp_path / "twice"))
    assert twice.returncode == 2 and f"and {parts[0]}" in twice.stderr  # a student counted twice is refused


def test_discover_names_students_by_folder_zip_and_prefix(tmp_path):
    entries, skipped = discover(a_class(tmp_path / "class"), tmp_path / "work")
    assert skipped == []
    assert [e.student for e in entries] == sorted(["compile_error_vec4_to_vec3", "correct_gl120", "doejane_12345",
                                                   "reflect_sign_flipped", "roesam_22222", "zipped_student"])
    doe = next(e for e in entries if e.student == "doejane_12345")
    assert sorted(p.name for p in doe.folder.iterdir()) == ["phong.frag", "phong.vert"]


def test_a_full_disk_stops_the_batch_with_a_message_and_resume_finishes_it(tmp_path):
    import resource

    root = copies("correct_gl120", 8, tmp_path / "class")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "shadergrade", "batch", str(root), "--out", str(out), "--jobs", "2", "--no-images"]
    limit = 3 * 9000  # about three result lines: the file system refuses the fourth, as a full disk would

    def small_disk() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300, preexec_fn=small_disk,
                          env={**os.environ, "SHADERGRADE_CACHE": "off"})
    assert proc.returncode == 3, proc.stderr  # a full disk is the machine's fault
    assert f"cannot write {out / 'results.jsonl'}" in proc.stderr and "--resume" in proc.stderr
    assert "Traceback" not in proc.stderr and "internal error" not in proc.stderr
    saved = (out / "results.jsonl").read_text().splitlines()
    assert 1 <= len(saved) < 8 and all(json.loads(line)["result"]["score"] == 1.0 for line in saved[:-1])
    resumed = shadergrade(*cmd[3:], "--resume")
    assert resumed.returncode == 0 and len(grades(out)) == 8


def test_an_output_folder_that_cannot_be_written_is_the_users_to_fix_not_a_bug(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("a file where a folder should be")
    for args in (["batch", str(SUBMISSIONS), "--out", str(blocker / "report")],
                 ["grade", str(SUBMISSIONS / "correct_gl120"), "--out", str(blocker / "out")],
                 ["report", str(blocker), "--out", str(blocker / "out")]):
        proc = shadergrade(*args)
        assert proc.returncode == 2 and "internal error" not in proc.stderr, proc.stderr
        assert str(blocker) in proc.stderr


def test_a_line_cut_off_mid_write_is_graded_again_and_the_next_line_stays_whole(tmp_path):
    root = a_class(tmp_path / "class")
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images").returncode == 0
    whole = grades(out)
    jsonl = out / "results.jsonl"
    data = jsonl.read_bytes()
    jsonl.write_bytes(data[:-200])  # the machine died while writing the last student's line
    resumed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume")
    assert resumed.returncode == 0 and "(5 already done)" in resumed.stdout
    assert grades(out) == whole
    lines = jsonl.read_text().splitlines()
    assert len(lines) == 7 and sum(1 for line in lines if line.startswith('{"schema"')) == 7
    assert json.loads(lines[-1])["schema"] == "shadergrade.batch/1"  # appended on a line of its own


def test_submissions_that_come_to_the_same_id_are_all_graded_and_told_apart(tmp_path):
    root = tmp_path / "class"
    root.mkdir()
    zip_of("shininess_ignored", root / "Doe_Jane.zip")
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "doe jane")
    shutil.copytree(SUBMISSIONS / "reflect_sign_flipped", root / "doe_jane")
    shutil.copytree(SUBMISSIONS / "ambient_times_ndotl", root / "doejane")
    for f in (SUBMISSIONS / "blinn_instead_of_phong").iterdir():
        shutil.copy(f, root / f"doejane_12345_67890_{f.name}")
    (root / "notes.txt").write_text("not a submission")
    (root / "\x1b[2Jclear.txt").write_text("an escape sequence in a file name")
    out = tmp_path / "out"
    proc = shadergrade("batch", str(root), "--out", str(out), "--jobs", "2", "--no-images")
    assert proc.returncode == 0, proc.stderr
    g = grades(out)
    # an id is the name where the name is one (folders first, then zips, then an LMS's files by user
    # id); a name that is no plain id, or whose id is taken (compared without case, as the report's
    # folders may be on a case-blind disk), gets a hash of its own source: the same on every run
    by_source = {row["source"]: s for s, row in g.items()}
    assert by_source["doe_jane/"] == "doe_jane" and by_source["doejane/"] == "doejane"
    assert re.fullmatch(r"doe_jane-[0-9a-f]{6}", by_source["doe jane/"])
    assert re.fullmatch(r"Doe_Jane-[0-9a-f]{6}", by_source["Doe_Jane.zip"])
    assert by_source["doejane_12345_67890_phong.frag; doejane_12345_67890_phong.vert"] == "doejane_12345"
    assert g[by_source["doe jane/"]]["percent"] == "100.0"  # the correct one
    assert len({row["percent"] for row in g.values()}) == 5  # five different submissions, none overwritten
    assert f"Doe_Jane.zip: the same id as another submission (Doe_Jane), graded as {by_source['Doe_Jane.zip']}" \
        in proc.stderr
    again, _ = discover(root, tmp_path / "again")  # the same ids on every run
    assert sorted(e.student for e in again) == sorted(g)
    assert "notes.txt" in proc.stderr and "\\x1b[2Jclear.txt" in proc.stderr  # what is skipped is said, safely
    assert "\x1b" not in proc.stderr
    rows = {json.loads(x)["student"]: json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()}
    assert f"graded as {by_source['doe jane/']}" in rows[by_source["doe jane/"]]["result"]["environment"]["notes"]


def test_resume_after_a_late_clashing_folder_never_hands_a_student_anothers_result(tmp_path):
    root = tmp_path / "class"
    root.mkdir()
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "doe_jane")
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images").returncode == 0
    assert {s: r["points"] for s, r in grades(out).items()} == {"doe_jane": "80"}
    # a late hand-in whose id clashes (without case) with the graded one: a broken shader
    shutil.copytree(SUBMISSIONS / "compile_error_vec4_to_vec3", root / "Doe_Jane")
    resumed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume")
    assert resumed.returncode == 0, resumed.stderr
    g = grades(out)
    by_source = {row["source"]: row for row in g.values()}
    assert set(by_source) == {"doe_jane/", "Doe_Jane/"} and len(g) == 2  # no stale row of the old id
    assert by_source["Doe_Jane/"]["points"] == "0" and by_source["doe_jane/"]["points"] == "80"


def test_the_batch_summary_names_every_kind_of_error_not_only_compile_errors(tmp_path):
    """Error students by why: a compile error, a contract error, a missing file, a hang; each once
    (a compile error before the timeout it also had)."""
    from shadergrade.batch import report
    from shadergrade.glsl import SourceProblem
    from shadergrade.results import BatchRow, CaseResult, GradeResult, Status

    def row(name: str, errors: tuple[SourceProblem, ...] = (), kind: str | None = None) -> BatchRow:
        case = CaseResult("01", "", Status.ERROR if kind or errors else Status.PASS, 0.0 if kind or errors else 10.0,
                          10.0, error_kind=kind)  # type: ignore[arg-type]
        return BatchRow(student=name, result=GradeResult(assignment="phong", submission=name, cases=(case,),
                                                         errors=errors, warnings=(), bindings=(), passing_score=0.8))

    rows = [row("ok"),
            row("c", (SourceProblem("phong.frag", 3, "error: x", "compile"),), "timeout"),
            row("l", (SourceProblem("phong.vert", None, "varying", "link"),), "link"),
            row("k", (SourceProblem("phong.vert", None, "names", "contract"),), "contract"),
            row("i", (SourceProblem("phong.vert", None, "no vertex shader found", "input"),), "input"),
            row("t", (), "timeout"), row("x", (), "crash")]
    o = report.overview([report.summary(r) for r in rows])
    assert o["error_kinds"] == [(2, "with compile or link errors"), (1, "with contract errors (names, types)"),
                                (1, "with missing or unreadable files"), (2, "whose shaders hung or crashed")]
    report.write_html(report.ClassRows.held(rows), tmp_path / "index.html")
    text = (tmp_path / "index.html").read_text()
    summary = text[text.index('<p id="summary">'):].split("</p>")[0]
    assert "2 with compile or link errors; 1 with contract errors" in summary and "2 whose shaders hung" in summary
