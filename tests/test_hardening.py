"""Hostile inputs and faults (issue 10): no silent zero, no poisoned cache, no crash, no hang.

Each test names the class it guards; docs/security.md lists them against the threat model.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import resource
import shutil
import socket
import stat
import subprocess
import sys
import textwrap
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT, SUBMISSIONS, copy_submission, edited_phong
from shadergrade.assignment import load_assignment
from shadergrade.errors import SceneError
from shadergrade.report.words import reason_words
from shadergrade.results import Status, phrase
from shadergrade.submission import load_submission

pytestmark = pytest.mark.usefixtures("session")


def shadergrade(*args: str, cwd: Path = ROOT, env: dict[str, str] | None = None, timeout: float = 300,
                **kw) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([sys.executable, "-m", "shadergrade", *args], capture_output=True, text=True, cwd=cwd,
                          env={**os.environ, "NO_COLOR": "1", **(env or {})}, timeout=timeout, **kw)
    assert "Traceback" not in proc.stdout + proc.stderr, proc.stderr
    return proc


def grades(out: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO((out / "grades.csv").read_text())))


def a_class(root: Path, n: int = 4) -> Path:
    for i, fixture in enumerate(["correct_gl120", "reflect_sign_flipped", "shininess_ignored", "correct_gl330"][:n]):
        shutil.copytree(SUBMISSIONS / fixture, root / f"student{i}")
    return root


# -- 1. nothing the tool fails to do is stored as a grade ------------------------------------------

def test_a_picture_that_cannot_be_written_stops_the_batch_and_resume_gives_the_whole_grades(tmp_path):
    root = a_class(tmp_path / "class")
    whole, out = tmp_path / "whole", tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(whole), "--jobs", "1").returncode == 0
    limit = 40_000  # each picture strip is larger: the file system refuses it, as a full disk would (EFBIG)

    def small_disk() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    failed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", preexec_fn=small_disk)
    assert failed.returncode == 3, failed.stderr  # the machine's fault (EFBIG), not the input's
    assert "cannot write" in failed.stderr and ".png" in failed.stderr and "--resume" in failed.stderr
    saved = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines() if x.strip()]
    assert all("result" in row for row in saved)  # no student was stored as an error or a zero
    resumed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert grades(out) == grades(whole)


def test_a_fault_of_ours_leaves_the_student_not_graded_and_resume_grades_them(tmp_path):
    root = a_class(tmp_path / "class", 3)
    out = tmp_path / "out"
    # a batch in which grading student1 raises, as a bug of ours would (forked workers inherit the patch)
    script = textwrap.dedent(f"""
        import sys
        import shadergrade.batch.run as run
        real = run._grade_one
        def buggy(entry, *args):
            if entry.student == "student1":
                raise KeyError("a bug")
            return real(entry, *args)
        run._grade_one = buggy
        from shadergrade.cli import main
        sys.exit(main(["batch", {str(root)!r}, "--out", {str(out)!r}, "--jobs", "1", "--no-images"]))
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 2, proc.stderr  # a run that lost a student does not say all is well
    assert "1 students were not graded" in proc.stderr and "--resume" in proc.stderr
    row = {r["student"]: r for r in grades(out)}["student1"]
    assert row["status"] == "not graded" and row["points"] == ""  # not a zero
    resumed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume")
    assert resumed.returncode == 0 and "(2 already done)" in resumed.stdout
    assert {r["student"]: r["status"] for r in grades(out)}["student1"] == "partial"


# -- 2. caches are data, verified ------------------------------------------------------------------

FIXTURES = ("correct_gl120", "reflect_sign_flipped")  # a pass, and a fail with its diagnosis


def _grades_json(cache: str) -> list[str]:
    rows = []
    for fixture in FIXTURES:
        proc = shadergrade("grade", str(SUBMISSIONS / fixture), "--json", env={"SHADERGRADE_CACHE": cache})
        r = json.loads(proc.stdout)
        rows.append(json.dumps([r["points"], [(c["id"], c["points"], c["reason"], [d["title"] for d in c["diagnosis"]])
                                              for c in r["cases"]]]))
    return rows


def test_corrupt_and_forged_cache_files_never_change_a_grade(tmp_path):
    from shadergrade.cache import store as cache_store

    uncached = _grades_json("off")
    cache = tmp_path / "cache"
    assert _grades_json(str(cache)) == uncached
    frames = sorted((cache / "references").glob("*.frame"))
    assert len(frames) > 20
    sketches = sorted((cache / "references").glob("*.sketches"))  # a failing case's requests' sketches
    assert len(sketches) > 2
    other_key = bytes(32)  # an attacker's own signing key: the user's is not in the cache folder
    for i, f in enumerate(frames):
        data = bytearray(f.read_bytes())
        how = i % 7
        if how == 0:  # a flipped byte in the picture
            data[len(data) // 2] ^= 0x40
        elif how == 1:  # cut off
            del data[len(data) // 3:]
        elif how == 2:  # another frame's file under this name
            data = bytearray(frames[(i + 1) % len(frames)].read_bytes())
        elif how == 3:  # an inconsistent header, re-signed with another key
            import hashlib
            import hmac

            head = len(cache_store.MAGIC) + 64
            body = bytearray(data[head:-32])
            body[0:8] = (70000).to_bytes(4, "little") * 2
            signed = bytes(data[:head]) + bytes(body)
            data = bytearray(signed + hmac.new(other_key, signed, hashlib.sha256).digest())
        elif how == 4:  # empty
            data = bytearray()
        elif how == 5:  # a white frame, well formed and signed with another key
            import hashlib
            import hmac

            head = bytes(data[:len(cache_store.MAGIC) + 64])
            body = bytearray(data[len(head):-32])
            body[8:8 + 3 * 256 * 256] = b"\xff" * (3 * 256 * 256)
            data = bytearray(head + bytes(body) + hmac.new(other_key, head + bytes(body), hashlib.sha256).digest())
        else:  # a pickle that would run code
            data = bytearray(b"\x80\x04cos\nsystem\n(S'touch " + str(tmp_path / "pwned").encode() + b"'\ntR.")
        f.write_bytes(bytes(data))
    for i, f in enumerate(sketches):  # every other one left whole: it sends the grade to the damaged frames
        if i % 2:
            import hashlib
            import hmac

            data = f.read_bytes()
            head = data[:len(cache_store.MAGIC) + 64]  # "nothing of any frame matches", signed with another key
            body = bytes(data[len(head):len(head) + 4]) + bytes(len(data) - len(head) - 36)
            f.write_bytes(head + body + hmac.new(other_key, head + body, hashlib.sha256).digest() if i % 4 == 1
                          else data[:-1])
    for f in (cache / "assignments").glob("*.json"):
        text = f.read_bytes().replace(b'"points": 10.0', b'"points": 99.0')  # a forged assignment
        f.write_bytes(text)
    (cache / "assignments" / "evil.pickle").write_bytes(b"cos\nsystem\n(S'touch pwned'\ntR.")
    catalogues = list((cache / "mistakes").glob("*.json"))
    assert catalogues  # the validated catalogue is cached too
    for f in catalogues:  # a forged catalogue: every mistake's title replaced
        f.write_bytes(f.read_bytes().replace(b'"title": "', b'"title": "FORGED '))
    assert _grades_json(str(cache)) == uncached
    assert not (tmp_path / "pwned").exists() and not (ROOT / "pwned").exists()


def test_the_cache_is_off_when_its_signing_key_is_readable_by_others(tmp_path, monkeypatch):
    from shadergrade.cache import store as refcache

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    refcache._secret.cache_clear()
    try:
        assert refcache.seal("k", b"body") is not None
        key = tmp_path / "config" / "shadergrade" / "cache.key"
        key.chmod(0o644)
        refcache._secret.cache_clear()
        assert refcache.seal("k", b"body") is None and refcache.unseal("k", b"anything") is None
    finally:
        refcache._secret.cache_clear()



def _first_key(queue, config, barrier):  # a process of the race below: forked, so a module-level function
    os.environ["XDG_CONFIG_HOME"] = config
    from shadergrade.cache import store

    store._secret.cache_clear()
    barrier.wait()  # every process asks for the key at the same moment
    queue.put(store._secret())


@pytest.mark.subprocess
def test_processes_that_make_the_signing_key_together_all_get_it(tmp_path):
    """A batch's workers start together and each asks for the cache's key the first time: one that
    read the file another had only just created would find it empty, and cache nothing for the
    whole batch (1 in 15 processes did, 8 at a time). The key appears whole or not at all."""
    import multiprocessing as mp

    ctx = mp.get_context("fork")
    for r in range(10):  # before the fix about half the rounds had a process without the key
        queue, barrier = ctx.Queue(), ctx.Barrier(8)
        config = str(tmp_path / f"config{r}")
        procs = [ctx.Process(target=_first_key, args=(queue, config, barrier)) for _ in range(8)]
        for proc in procs:
            proc.start()
        keys = [queue.get(timeout=60) for _ in procs]
        for proc in procs:
            proc.join(60)
        assert None not in keys and len(set(keys)) == 1, r
        assert os.listdir(Path(config) / "shadergrade") == ["cache.key"]  # no half-made file left


def test_the_signing_key_is_made_where_the_file_system_has_no_hard_links(tmp_path, monkeypatch):
    from shadergrade.cache import store

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.setattr(os, "link", lambda *a: (_ for _ in ()).throw(PermissionError(1, "no hard links here")))
    store._secret.cache_clear()
    try:
        key = store._secret()
        assert key is not None and len(key) == 32
        assert os.listdir(tmp_path / "config" / "shadergrade") == ["cache.key"]
        store._secret.cache_clear()
        assert store._secret() == key  # read back, not made again
    finally:
        store._secret.cache_clear()

# -- 3. special files and hostile names ------------------------------------------------------------

def _fifo(path: Path) -> Path:
    os.mkfifo(path)
    return path


def test_special_files_in_a_submission_are_skipped_and_listed_never_opened(tmp_path):
    a = load_assignment("phong")
    folder = copy_submission("correct_gl120", tmp_path / "s")
    (folder / "phong.frag").unlink()
    _fifo(folder / "phong.frag")  # would block a read for ever
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(folder / "notes.sock"))
    nested = tmp_path / "upload" / "inner"
    shutil.copytree(folder, nested, ignore=shutil.ignore_patterns("*.sock", "phong.frag"))
    _fifo(nested / "extra.frag")
    try:
        t0 = time.monotonic()
        sub = load_submission(folder, a.spec.files)
        nested_sub = load_submission(tmp_path / "upload", a.spec.files)
        assert time.monotonic() - t0 < 5
    finally:
        sock.close()
    assert sub.fragment is None and any("phong.frag (a FIFO)" in n and "notes.sock (a socket)" in n
                                        for n in sub.notes)
    assert nested_sub.fragment is None and any("extra.frag (a FIFO)" in n for n in nested_sub.notes)


def test_a_device_or_a_file_that_lies_about_its_size_is_read_safely():
    from shadergrade.glsl import MAX_SOURCE_BYTES, decode_source
    from shadergrade.safefile import NotRegular, read_regular, special_kind

    assert special_kind(os.stat("/dev/null").st_mode) == "a character device"
    with pytest.raises(NotRegular, match="character device"):
        read_regular(Path("/dev/zero"), 100)  # endless: never read
    data, size = read_regular(Path("/proc/self/status"), 10)  # stat says 0 bytes; it holds more
    assert size == 0 and len(data) == 11  # the cap holds while reading
    big = b"x" * (MAX_SOURCE_BYTES + 1)
    problem = decode_source(big, file="a.frag", stage="fragment", size=0)
    assert problem.kind == "input" and "limit" in problem.message


def test_special_files_anywhere_in_a_batch_are_skipped_and_listed(tmp_path):
    root = a_class(tmp_path / "class", 2)
    _fifo(root / "fifo_student.zip")
    _fifo(root / "doejane_12345_67890_phong.frag")  # an LMS flat file name
    _fifo(root / "student0" / "extra.vert")
    with zipfile.ZipFile(root / "zipped.zip", "w") as z:
        for f in (SUBMISSIONS / "correct_gl120").iterdir():
            z.write(f, f"zipped/{f.name}")
        info = zipfile.ZipInfo("zipped/pipe2.frag")  # an entry that says it is a FIFO
        info.external_attr = (stat.S_IFIFO | 0o644) << 16
        z.writestr(info, b"")
    out = tmp_path / "out"
    proc = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "fifo_student.zip (a FIFO)" in proc.stderr and "doejane_12345_67890_phong.frag (a FIFO)" in proc.stderr
    rows = {r["student"]: r for r in grades(out)}
    assert rows["zipped"]["percent"] == "100.0" and rows["student0"]["percent"] == "100.0"
    results = {json.loads(x)["student"]: json.loads(x)["result"] for x in (out / "results.jsonl").read_text()
               .splitlines()}
    assert "pipe2.frag (a FIFO)" in results["zipped"]["environment"]["notes"]
    assert "extra.vert (a FIFO)" in results["student0"]["environment"]["notes"]


def test_names_that_are_not_utf8_or_hold_control_characters_reach_every_output_safely(tmp_path):
    parent = os.fsencode(tmp_path)
    folder = os.fsdecode(parent + b"/stu\xffdent\x1b[2J")
    os.mkdir(folder)
    for name, src in ((b"ve\xffrt.vert", "phong.vert"), (b"ph\x1b[31mong\n::error::pwned.frag", "phong.frag")):
        (Path(folder) / os.fsdecode(name)).write_bytes((SUBMISSIONS / "compile_error_vec4_to_vec3" / src)
                                                       .read_bytes())
    out, junit = tmp_path / "out", tmp_path / "junit.xml"
    env = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
           "GITHUB_OUTPUT": str(tmp_path / "gh.txt"), "GITHUB_WORKSPACE": str(tmp_path)}
    proc = shadergrade("grade", folder, "--out", str(out), "--junit", str(junit), env=env)
    assert proc.returncode == 1, proc.stderr
    printed = proc.stdout + proc.stderr
    assert "\x1b" not in printed and "\\x1b[2J" in printed and "\\xff" in printed
    ours = [line for line in printed.splitlines() if line.lstrip().startswith("::")]
    assert ours and all(line.startswith(("::error ", "::warning ", "::error title=shadergrade::")) for line in ours)
    assert not any(line.lstrip().startswith("::error::pwned") for line in printed.splitlines())
    ET.parse(junit)  # well-formed XML
    junit_text = junit.read_text()
    assert "\x1b" not in junit_text and "ve\\xffrt.vert" in junit_text
    result = json.loads((out / "result.json").read_text())
    assert "\\x1b[2J" in result["submission"] and "\\xff" in result["submission"]
    summary = (tmp_path / "summary.md").read_text()
    assert "\x1b" not in summary and "\n::error" not in summary
    gs = tmp_path / "gs.json"
    assert shadergrade("grade", folder, "--format", "gradescope", "--output", str(gs)).returncode == 1
    gs_text = json.loads(gs.read_text())["output"]
    assert "\x1b" not in gs_text


# -- 4. YAML cannot exhaust memory, paths stay inside ------------------------------------------------

BILLION_LAUGHS = "".join(f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9) if i else ', '.join(['lol'] * 9)}]\n"
                         for i in range(10))


@pytest.mark.parametrize("text, words", [
    (BILLION_LAUGHS, "expand to more than"),
    ("a: &a [*a]\n", "recursive anchor"),
    ("light:\n  color: [1, 1, 1]\nmesh: {shape: sphere}\nlight: {position: [1, 2, 3, 1]}\n",
     "line 4: `light` is given twice (lines 1 and 4)"),
    ("material:\n  ka: 0.5\n  kd: 0.3\n  ka: 0.9\n", "`material.ka` is given twice (lines 2 and 4)"),
    ("x: " + "[" * 60 + "]" * 60 + "\n", "levels deep"),
])
def test_a_yaml_bomb_or_duplicate_key_is_a_clear_error_within_a_second(tmp_path, text, words):
    from shadergrade.assignment import load_scene

    path = tmp_path / "scene.yaml"
    path.write_text(text)
    t0 = time.monotonic()
    with pytest.raises(SceneError) as err:
        load_scene(path)
    assert time.monotonic() - t0 < 1.0
    assert words in str(err.value) and str(path) in str(err.value)


@pytest.mark.parametrize("old, new, words", [
    ('scenes: "scenes/*.yaml"', 'scenes: "/etc/*.yaml"', "is not relative"),
    ('scenes: "scenes/*.yaml"', 'scenes: ["scenes/*.yaml", "../*.yaml"]', "outside the assignment's folder"),
    ('scenes: "scenes/*.yaml"', 'scenes: ["scenes/*.yaml", "~/x/*.yaml"]', "is not relative"),
])
def test_scene_globs_that_leave_the_folder_are_errors_naming_the_file(tmp_path, old, new, words):
    folder = edited_phong(tmp_path / "a")
    path = folder / "assignment.yaml"
    path.write_text(path.read_text().replace(old, new))
    (tmp_path / "outside.yaml").write_text("mesh: {shape: sphere}\n")
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert words in str(err.value) and "assignment.yaml line" in str(err.value)


@pytest.mark.parametrize("mesh, words", [
    ("{file: /etc/passwd}", "outside the assignment's folder"),
    ("{file: ../../../../../../../etc/passwd}", "outside the assignment's folder"),
    ("{file: missing.obj}", "cannot read missing.obj"),
    ("{shape: sphere, segments: 512, rings: 512}", "524,288 triangles; at most 200,000"),
    ("{file: heavy.obj}", "has 200,001 triangles"),
])
def test_a_mesh_outside_the_folder_or_too_heavy_is_a_clear_error(tmp_path, mesh, words):
    folder = edited_phong(tmp_path / "a", "01-sphere-front.yaml", "mesh: {shape: sphere, segments: 48, rings: 24}",
                          f"mesh: {mesh}")
    (folder / "scenes" / "heavy.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "f 1 2 3\n" * 200_001)
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert words in str(err.value) and "01-sphere-front.yaml line 3" in str(err.value), str(err.value)


def test_a_reference_that_runs_out_of_time_blames_the_scene_not_the_student():
    import dataclasses

    from shadergrade.gl.seam import RenderFault
    from shadergrade.gl.server import RemoteGL
    from shadergrade.grading.run import _fault_cases
    from shadergrade.grading.session import Session
    from shadergrade.limits import Budget

    a = load_assignment("phong")
    gl = RemoteGL()
    try:
        r = Session(gl)
        scene = dataclasses.replace(a.scenes[0], size=(2048, 2048))  # a scene far heavier than its limit
        sp = r.scene_plan(a, scene)
        r.reference(a, sp.variants[0])  # compiled under the ordinary limit
        gl.begin(Budget(request_cpu_s=0.0001))  # and now every draw is too slow
        with pytest.raises(RenderFault) as fault:
            r.reference_frames(a, scene, sp.variants[0], (None, *sp.terms))
        assert fault.value.kind == "timeout" and fault.value.scene
    finally:
        gl.close()
    [done, *_] = list(_fault_cases(a.scenes, list(range(len(a.scenes))), fault.value))
    assert done.result.why is not None and done.result.why.kind == "scene-timeout"
    # the words test of the kind: the scene is blamed, never the student's loop
    assert "while rendering the reference: the scene is too heavy" in reason_words(done.result)
    assert "loop" not in reason_words(done.result)


# -- 5. deterministic limits ---------------------------------------------------------------------

@pytest.mark.parametrize("fixture", ["infinite_loop", "endless_loop"])  # ends by itself after long; never ends
def test_a_shader_that_takes_seconds_a_scene_is_a_timeout_on_every_run(fixture):
    from shadergrade.grading.worker import Worker

    a = load_assignment("phong")
    sub = load_submission(SUBMISSIONS / fixture, a.spec.files)
    verdicts = []
    with Worker().start() as worker:  # the default limits, as a course runs them
        for _ in range(2):  # the same verdict again; five runs near the limit: tests/test_limits.py
            result, _ = worker.grade(a, sub)
            verdicts.append((result.score, [(c.status, c.error_kind, c.why) for c in result.cases]))
    assert len(set(map(repr, verdicts))) == 1, verdicts  # the same verdict on every run
    score, cases = verdicts[0]
    assert score == 0.0 and cases[0][:2] == (Status.ERROR, "timeout")
    assert cases[0][2] == phrase("timeout", message="stopped after 2 s (and after 4 s on a second try)",
                                 case="01-sphere-front")


# -- 6. names mean what they say ---------------------------------------------------------------------

def test_a_bare_assignment_name_is_the_shipped_one_whatever_folder_is_around(tmp_path):
    decoy = edited_phong(tmp_path / "phong")
    text = (decoy / "assignment.yaml").read_text().replace("passing_score: 0.8", "passing_score: 0.0")
    (decoy / "assignment.yaml").write_text(text)
    template = str(ROOT / "student_template")
    shipped = json.loads(shadergrade("grade", template, "--assignment", "phong", "--json", cwd=tmp_path).stdout)
    assert shipped["passing_score"] == 0.8 and not shipped["passed"]
    local = json.loads(shadergrade("grade", template, "--assignment", "./phong", "--json", cwd=tmp_path).stdout)
    assert local["passing_score"] == 0.0 and local["passed"]
    hint = shadergrade("grade", template, "--assignment", "mine", cwd=tmp_path)
    assert hint.returncode == 2 and "no shipped assignment `mine`" in hint.stderr
    # a student repository holding a folder named like the assignment its shadergrade.yaml names
    repo = shutil.copytree(ROOT / "student_template", tmp_path / "repo")
    shutil.copytree(decoy, repo / "phong")
    checked = shadergrade("check", str(repo), "--format", "json", "--output", str(tmp_path / "r.json"))
    assert checked.returncode == 1 and json.loads((tmp_path / "r.json").read_text())["passing_score"] == 0.8


# -- 7. student text is inert on every channel ----------------------------------------------------

EVIL = ("[click](https://evil.example/x) ![img](https://evil.example/a.png) <img src=x onerror=alert(1)> `rm -rf` "
        "##[error]boom")


def test_student_text_cannot_become_markup_a_link_or_a_workflow_command(tmp_path):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    frag.write_text(frag.read_text().replace("void main()", f"#error {EVIL}\n::error::injected\nvoid main()", 1))
    env = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
           "GITHUB_OUTPUT": str(tmp_path / "gh.txt"), "GITHUB_WORKSPACE": str(folder)}
    proc = shadergrade("grade", str(folder), env=env)
    for line in (proc.stdout + proc.stderr).splitlines():  # what the runner reads as commands
        assert "##[" not in line
        if line.lstrip().startswith("::"):
            assert line.startswith(("::error file=", "::warning file=", "::error title=shadergrade::")), line
    summary = (tmp_path / "summary.md").read_text()
    gs = tmp_path / "gs.json"
    shadergrade("grade", str(folder), "--format", "gradescope", "--output", str(gs))
    outputs = [summary, json.loads(gs.read_text())["output"],
               *(t["output"] for t in json.loads(gs.read_text())["tests"])]
    assert any("evil" in text for text in outputs)  # the student's words are shown ...
    for text in outputs:  # ... as text: no link, image, tag, code span or autolink opens
        assert "<img" not in text and "](" not in text and "https:" not in text and " `rm" not in text
    assert "\\]\\(https\\:" in summary and "&lt;img" in summary and "\\`rm" in summary


def test_csv_cells_never_start_a_formula(tmp_path):
    root = tmp_path / "class"
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "-2+3")
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "=cmd")
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images").returncode == 0
    rows = {r["source"]: r["student"] for r in grades(out)}
    assert set(rows) == {"'-2+3/", "'=cmd/"}  # the source column neutralised too
    assert re.fullmatch(r"'-2_3-[0-9a-f]{6}", rows["'-2+3/"]) and re.fullmatch(r"cmd-[0-9a-f]{6}", rows["'=cmd/"])
    assert not any(cell[:1] and cell[:1] in "=+-@" for row in csv.reader(io.StringIO((out / "grades.csv").read_text()))
                   for cell in row if not cell.replace(".", "").isdigit())  # empty cells (no LMS) start nothing


# -- 8. malformed but well-formed data ------------------------------------------------------------

def test_valid_json_that_is_no_result_is_skipped_with_a_warning_everywhere(tmp_path):
    root = a_class(tmp_path / "class", 2)
    out = tmp_path / "out"
    assert shadergrade("batch", str(root), "--out", str(out), "--jobs", "1").returncode == 0
    jsonl = out / "results.jsonl"
    good = jsonl.read_text().splitlines()
    first = json.loads(good[0])
    bogus = [
        {"schema": "shadergrade.batch/1"},
        {"schema": "shadergrade.batch/1", "student": "x", "result": {"points": "ten"}},
        {"schema": "shadergrade.batch/1", "student": "../../etc", "result": first["result"]},
        {**first, "student": "y", "result": {**first["result"], "cases": [{**first["result"]["cases"][0],
                                                                          "artifacts": {"student": "javascript:x"}}]}},
        [1, 2, 3], "text", 7,
    ]
    jsonl.write_text("\n".join([good[0], *map(json.dumps, bogus), good[1]]) + "\n")
    report = shadergrade("report", str(jsonl), "--out", str(tmp_path / "rebuilt"))
    assert report.returncode == 0 and report.stderr.count("skipped") == len(bogus)
    assert {r["student"] for r in grades(tmp_path / "rebuilt")} == {"student0", "student1"}
    assert "javascript:" not in (tmp_path / "rebuilt" / "index.html").read_text()
    resumed = shadergrade("batch", str(root), "--out", str(out), "--jobs", "1", "--resume")
    assert resumed.returncode == 0 and "(2 already done)" in resumed.stdout and "skipped" in resumed.stderr
    merged = shadergrade("merge", str(out), "--out", str(tmp_path / "merged"))
    assert merged.returncode == 0 and "merged 2 students" in merged.stdout


def test_two_runs_writing_one_output_folder_are_refused(tmp_path):
    from shadergrade.batch.lock import lock

    root = a_class(tmp_path / "class", 1)
    out = tmp_path / "out"
    out.mkdir()
    with lock(out):
        for args in (["batch", str(root), "--out", str(out)], ["merge", str(out), "--out", str(out)]):
            proc = shadergrade(*args)
            assert proc.returncode == 2 and f"process {os.getpid()}) is writing {out}" in proc.stderr, proc.stderr
    assert shadergrade("batch", str(root), "--out", str(out), "--no-images").returncode == 0  # released


# -- 9. messages that used to mislead ---------------------------------------------------------------

@pytest.mark.parametrize("encoding, name", [("utf-16", "UTF-16"), ("utf-16-le", "UTF-16"), ("utf-32", "UTF-32"),
                                            ("utf-32-be", "UTF-32")])
def test_a_utf16_or_utf32_file_is_named_as_such(tmp_path, encoding, name, grade):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    frag.write_bytes(frag.read_text().encode(encoding))
    [e] = grade(folder).errors
    assert e.file == "phong.frag" and f"saved as {name}" in e.message and "save it as UTF-8" in e.message
    assert "binary" not in e.message


def test_an_oversized_uniform_array_is_reported_where_it_is_declared(tmp_path, grade):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text().replace("uniform float ks;", "uniform float ks;\nuniform vec4 lights[100000];")
    frag.write_text(text.replace("gl_FragColor = vec4(", "gl_FragColor = lights[int(ks)] + vec4("))
    result = grade(folder)
    line = text.splitlines().index("uniform vec4 lights[100000];") + 1
    assert [(e.file, e.line) for e in result.errors] == [("phong.frag", line)]
    assert "`lights[100000]` is larger than the GL driver allows" in result.errors[0].message


@pytest.mark.parametrize("directive", [
    "#line 9000 7",
    "#/**/line 9000 7",  # a comment is white space to the preprocessor
    "#\\\nline 9000 7",  # a backslash-newline joins the two lines
    "  # /* a\n long comment */ line 9000 7",
    "/* before */ #line 9000 7",
])
def test_a_line_directive_cannot_move_a_reported_error(tmp_path, grade, directive):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text().replace("#version 120\n", f"#version 120\n{directive}\n")
    text = text.replace("vec3 N = normalize(vNorm);", "vec3 N = normalize(vNorm)")
    frag.write_text(text)
    result = grade(folder)
    bad = text.splitlines().index("    vec3 N = normalize(vNorm)") + 1
    assert result.errors and all(e.file == "phong.frag" and e.line in (bad, bad + 1) for e in result.errors), \
        result.errors
    assert any("`#line` directives are ignored" in n for n in result.environment.get("notes", "").split("; "))


def test_run_autograder_grades_with_the_shipped_assignment_from_any_working_directory(tmp_path):
    zip_path = tmp_path / "autograder.zip"
    assert shadergrade("gradescope", "build", "--assignment", "phong", "--output", str(zip_path)).returncode == 0
    root = tmp_path / "autograder"
    with zipfile.ZipFile(zip_path) as z:
        z.extractall(root / "source")
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "submission")
    # the submission brings a decoy assignment of the same name, and run_autograder starts inside it
    decoy = edited_phong(root / "submission" / "phong")
    for extra in sorted((decoy / "scenes").glob("*.yaml"))[1:]:
        extra.unlink()
    shim = tmp_path / "shadergrade"
    shim.write_text(f"#!/bin/sh\nexec {sys.executable} -m shadergrade \"$@\"\n")
    shim.chmod(0o755)
    script = root / "source" / "run_autograder"
    script.chmod(0o755)
    done = subprocess.run([str(script)], env={**os.environ, "AUTOGRADER_ROOT": str(root), "SHADERGRADE": str(shim),
                                              "PYTHONPATH": str(ROOT)},
                          capture_output=True, text=True, timeout=300, cwd=root / "submission")
    assert done.returncode == 0, done.stderr
    r = json.loads((root / "results" / "results.json").read_text())
    scenes = [t for t in r["tests"] if t["max_score"] > 0]
    assert len(scenes) == 8 and r["score"] == 80  # the shipped phong's eight scenes, not the decoy's one
