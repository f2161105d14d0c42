"""Who is who in a class download (issue 23, points 6, 7 and 9): no GL, no subprocess but one.

Identity is the LMS's user id where the layout has one, never the name; each layout is matched
with a pattern anchored at both ends, so a student's own file name cannot pass for another
LMS's form of somebody else's; ids come from their source alone; and a fault of the machine
while a zip is unpacked is the machine's, never a student's result.

The names follow each LMS's own download conventions (see tests/test_lms.py's docstring):
Canvas `lastfirst[_LATE]_USERID_ATTACHMENTID_file`, Moodle `Full Name_PARTICIPANTID_
assignsubmission_file_file`, Blackboard `ASSIGNMENT_USER_attempt_YYYY-MM-DD-HH-MM-SS_file` beside
the attempt's receipt `ASSIGNMENT_USER_attempt_YYYY-MM-DD-HH-MM-SS.txt`.
"""

from __future__ import annotations

import errno
import io
import re
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT
from shadergrade.batch.intake import discover, extract_zip
from shadergrade.errors import MachineError

VS = "attribute vec4 vPosition; void main() {{ gl_Position = vPosition; }} // {who}\n"
FS = "void main() {{ gl_FragColor = vec4(1.0); }} // {who}\n"


def hand_in(root: Path, prefix: str, who: str) -> None:
    root.mkdir(parents=True, exist_ok=True)
    (root / f"{prefix}phong.vert").write_text(VS.format(who=who))
    (root / f"{prefix}phong.frag").write_text(FS.format(who=who))


def whose(entry) -> str:
    """Whose work an entry's folder holds (the comment each hand-in carries)."""
    text = next(entry.folder.rglob("*phong.frag")).read_text()
    return re.search(r"// (\S+)", text).group(1)


def test_two_canvas_students_of_the_same_name_are_two_students(tmp_path):
    root = tmp_path / "class"
    hand_in(root, "smithjane_1001_5001_", "jane-1001")
    hand_in(root, "smithjane_1013_5002_", "jane-1013")
    entries, skipped = discover(root, tmp_path / "work")
    assert skipped == []
    assert {e.student: (e.lms.user_id, whose(e)) for e in entries} == {
        "smithjane_1001": ("1001", "jane-1001"), "smithjane_1013": ("1013", "jane-1013")}


def test_a_file_named_like_another_lms_form_stays_its_uploaders(tmp_path):
    # Canvas: mallory uploads `jdoe_attempt_<date>_phong.frag`, Blackboard's form of jdoe's attempt
    canvas = tmp_path / "canvas"
    hand_in(canvas, "doejohn_1002_6001_", "jdoe")
    hand_in(canvas, "mallorym_1001_6002_Lab 3_jdoe_attempt_2099-01-01-00-00-00_", "mallory")
    entries, _ = discover(canvas, tmp_path / "w1")
    assert {e.student: whose(e) for e in entries} == {"doejohn_1002": "jdoe", "mallorym_1001": "mallory"}
    # the same among Blackboard students: the first `_USER_attempt_DATE` names the uploader
    board = tmp_path / "blackboard"
    hand_in(board, "Lab 3_jdoe_attempt_2024-03-01-10-00-00_", "jdoe")
    (board / "Lab 3_jdoe_attempt_2024-03-01-10-00-00.txt").write_text("receipt")
    hand_in(board, "Lab 3_mallory_attempt_2024-03-01-11-00-00_x_jdoe_attempt_2099-01-01-00-00-00_", "mallory")
    (board / "Lab 3_mallory_attempt_2024-03-01-11-00-00.txt").write_text("receipt")
    entries, skipped = discover(board, tmp_path / "w2")
    assert {e.student: whose(e) for e in entries} == {"jdoe": "jdoe", "mallory": "mallory"}
    assert skipped == []  # receipts are receipts, not files nobody graded
    # and in a download that mixes both, Canvas's upload is no Blackboard attempt of jdoe's
    hand_in(board, "mallorym_1001_6002_jdoe_attempt_2099-01-01-00-00-00_", "mallory-canvas")
    entries, _ = discover(board, tmp_path / "w3")
    assert {e.student: whose(e) for e in entries}["jdoe"] == "jdoe"
    assert {e.lms.lms for e in entries if whose(e) == "mallory-canvas"} == {"canvas"}


def test_ids_come_from_their_source_and_never_from_a_count(tmp_path):
    root = tmp_path / "class"
    hand_in(root / "doe_jane", "", "doe_jane")
    first = {e.source: e.student for e in discover(root, tmp_path / "w1")[0]}
    # later: a folder that clashes without case, one that is no plain id, and one named like a made id
    hand_in(root / "Doe_Jane", "", "Doe_Jane")
    hand_in(root / "doe jane", "", "doe-space-jane")
    hand_in(root / "doe_jane-2", "", "doe_jane-2")
    entries, _ = discover(root, tmp_path / "w2")
    ids = {e.source: e.student for e in entries}
    assert len(set(ids.values())) == 4 and len({i.lower() for i in ids.values()}) == 4
    assert ids["doe_jane-2/"] == "doe_jane-2"  # a name that is an id stays its own
    assert all(whose(e) == {"doe_jane/": "doe_jane", "Doe_Jane/": "Doe_Jane", "doe jane/": "doe-space-jane",
                            "doe_jane-2/": "doe_jane-2"}[e.source] for e in entries)
    again = {e.source: e.student for e in discover(root, tmp_path / "w3")[0]}
    assert again == ids  # the same ids every run
    # an id can move when a clashing folder arrives (here `Doe_Jane/` sorts first), but only to a hash of
    # its own source: --resume keeps a line only for the source that wrote it (tests/test_batch.py)
    assert first == {"doe_jane/": "doe_jane"} and re.fullmatch(r"doe_jane-[0-9a-f]{6}", ids["doe_jane/"])


def test_a_canvas_zip_keeps_its_lms_ids(tmp_path):
    root = tmp_path / "class"
    root.mkdir()
    with zipfile.ZipFile(root / "leeann_1009_5016_lab3.zip", "w") as z:
        z.writestr("lab3/phong.vert", VS.format(who="ann"))
        z.writestr("lab3/phong.frag", FS.format(who="ann"))
    [entry], skipped = discover(root, tmp_path / "work")
    assert skipped == [] and entry.student == "leeann_1009" and whose(entry) == "ann"
    assert (entry.lms.lms, entry.lms.user_id, entry.lms.submission_id) == ("canvas", "1009", "5016")
    assert entry.source == "leeann_1009_5016_lab3.zip"


def test_a_flat_file_over_the_cap_is_said_not_dropped(tmp_path):
    root = tmp_path / "class"
    hand_in(root, "leeann_1009_5016_", "ann")
    (root / "leeann_1009_5017_huge.txt").write_bytes(b"x" * (3 * 2**20))
    [entry], _ = discover(root, tmp_path / "work")
    assert "huge.txt is more than 2 MB" in entry.note and whose(entry) == "ann"


def test_a_zip_whose_directory_claims_a_million_entries_is_refused_from_its_end_record(tmp_path):
    """The end record is read first: no directory is parsed, no memory spent (before: 110 s, 506 MB)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("phong.frag", FS.format(who="x"))
    data = bytearray(buf.getvalue())
    at = data.rfind(b"PK\x05\x06")
    data[at + 8:at + 12] = struct.pack("<HH", 0xFFFF, 0xFFFF)  # entries on this disk, in all
    zip64_end = struct.pack("<4sQHHIIQQQQ", b"PK\x06\x06", 44, 45, 45, 0, 0, 1_000_000, 1_000_000, 46_000_000, 0)
    offset = at
    locator = struct.pack("<4sIQI", b"PK\x06\x07", 0, offset, 1)
    data[at:at] = zip64_end + locator
    path = tmp_path / "bomb.zip"
    path.write_bytes(bytes(data))
    why, _ = extract_zip(path, tmp_path / "out")
    assert why == "the zip holds 1000000 entries (at most 200)"
    plain = tmp_path / "plain.zip"
    body = bytearray(buf.getvalue())
    at = body.rfind(b"PK\x05\x06")
    body[at + 12:at + 16] = struct.pack("<I", 50 * 2**20)  # a 50 MB directory
    plain.write_bytes(bytes(body))
    why, _ = extract_zip(plain, tmp_path / "out2")
    assert why.startswith("the zip's directory is 50.0 MB")
    (tmp_path / "no.zip").write_bytes(b"not a zip at all")
    assert extract_zip(tmp_path / "no.zip", tmp_path / "out3")[0].startswith("the file is not a zip archive")


def test_a_zip_refusal_shows_no_path_of_this_machine_or_python_repr(tmp_path):
    broken = tmp_path / "broken.zip"
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("phong.frag", FS.format(who="x") * 50)
    data = bytearray(buf.getvalue())
    data[40:60] = b"\x00" * 20  # the compressed data, damaged
    broken.write_bytes(bytes(data))
    why, _ = extract_zip(broken, tmp_path / "deep" / "er" / "out")
    assert why.startswith("the zip cannot be read (")
    assert str(tmp_path) not in why and "Error(" not in why and "<" not in why, why


def test_a_full_disk_while_unpacking_is_the_machines_fault_not_the_zips(tmp_path, monkeypatch):
    path = tmp_path / "s.zip"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("phong.frag", FS.format(who="x"))

    class Full(io.RawIOBase):
        def writable(self) -> bool:
            return True

        def write(self, b) -> int:
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(Path, "open", lambda self, mode="r", *a, **k: Full())
    with pytest.raises(MachineError, match="No space left on device") as caught:
        extract_zip(path, tmp_path / "out")
    assert caught.value.exit_code == 3 and "--resume" in str(caught.value)


@pytest.mark.subprocess
def test_a_file_too_big_for_the_process_while_unpacking_stops_the_batch_with_exit_3(tmp_path):
    """EFBIG (the process's file size limit), in a real batch: no student is given a grade for it."""
    root = tmp_path / "class"
    root.mkdir()
    with zipfile.ZipFile(root / "ann.zip", "w") as z:
        z.writestr("phong.vert", VS.format(who="ann") + "//" + "x" * 200_000)
        z.writestr("phong.frag", FS.format(who="ann"))
    out = tmp_path / "out"
    script = ("import resource, sys; resource.setrlimit(resource.RLIMIT_FSIZE, (100_000, 100_000)); "
              "from shadergrade.cli import main; sys.exit(main(sys.argv[1:]))")
    proc = subprocess.run([sys.executable, "-c", script, "batch", str(root), "--out", str(out), "--jobs", "1"],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 3, proc.stderr
    assert "cannot unpack ann.zip: File too large" in proc.stderr and "--resume" in proc.stderr
    assert not (out / "results.jsonl").exists() or "ann" not in (out / "results.jsonl").read_text()


# -- bounded and inert (issue 23, point 9) -----------------------------------------------------------

def test_the_shaders_are_found_by_name_whatever_else_the_folder_holds(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    files = load_assignment("phong").spec.files
    folder = tmp_path / "s"
    folder.mkdir()
    for i in range(1000):  # a build folder's worth of other files, sorting before the shaders
        (folder / f"a{i:04d}.png").write_bytes(b"")
    (folder / "phong.vert").write_text(VS.format(who="x"))
    (folder / "phong.frag").write_text(FS.format(who="x"))
    sub = load_submission(folder, files)
    assert sub.complete and not sub.problems


def test_a_folder_named_like_a_shader_is_told_as_such(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    folder = tmp_path / "s"
    (folder / "phong.frag").mkdir(parents=True)
    (folder / "phong.vert").write_text(VS.format(who="x"))
    sub = load_submission(folder, load_assignment("phong").spec.files)
    [problem] = sub.problems
    assert problem.message == "phong.frag is a folder, not a file: the fragment shader must be a plain file"


@pytest.mark.subprocess
def test_a_fifo_at_the_cache_key_never_blocks_a_grade(tmp_path):
    import os
    import time

    config = tmp_path / "config" / "shadergrade"
    config.mkdir(parents=True)
    os.mkfifo(config / "cache.key", 0o600)
    script = ("import os, sys; os.environ['XDG_CONFIG_HOME'] = sys.argv[1]; "
              "from shadergrade.cache.store import _secret; print(_secret())")
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, "-c", script, str(tmp_path / "config")], capture_output=True, text=True,
                          timeout=30)
    assert proc.stdout.strip() == "None" and time.monotonic() - t0 < 10  # no key: no cache, and no hang


@pytest.mark.parametrize("text, said", [
    ("? [a, b]\n: 1\n", "line 1: a key of `the top level` is a list or a mapping; keys are plain names"),
    ("light:\n  ? {x: 1}\n  : 2\n", "line 2: a key of `light` is a list or a mapping; keys are plain names"),
    ("points: [" + ", ".join("1" for _ in range(30_000)) + "]\n", "it holds 30,003 values (at most 20,000)"),
    ("a: &x [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\nb: &y [*x, *x, *x, *x, *x, *x, *x, *x, *x, *x]\n"
     "c: &z [*y, *y, *y, *y, *y, *y, *y, *y, *y, *y]\nd: &w [*z, *z, *z, *z, *z, *z, *z, *z, *z, *z]\n"
     "e: [*w, *w, *w, *w, *w, *w, *w, *w, *w, *w]\n",
     "its aliases (`*name`) expand to more than 20,000 values"),
])
def test_yaml_a_reader_cannot_use_gets_the_right_message(tmp_path, text, said):
    from shadergrade.errors import SceneError
    from shadergrade.yamlfile import read_yaml

    path = tmp_path / "scene.yaml"
    path.write_text(text)
    with pytest.raises(SceneError) as caught:
        read_yaml(path)
    assert said in str(caught.value)
    assert ("billion laughs" in str(caught.value)) == ("aliases" in said)


def test_a_zip_named_like_an_lms_file_in_a_class_of_zips_is_the_students_zip(tmp_path):
    root = tmp_path / "class"
    root.mkdir()
    for name in ("ann.zip", "ben.zip", "jane_2024_lab3.zip"):
        with zipfile.ZipFile(root / name, "w") as z:
            z.writestr("phong.vert", VS.format(who=name))
            z.writestr("phong.frag", FS.format(who=name))
    entries, skipped = discover(root, tmp_path / "work")
    assert skipped == [] and sorted(e.student for e in entries) == ["ann", "ben", "jane_2024_lab3"]
    assert all(e.lms is None for e in entries)


def test_the_missing_file_message_names_the_folder_when_grading_dot(tmp_path, monkeypatch):
    """`shadergrade grade .` in an empty folder said "in /" (Path(".").name is empty)."""
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    folder = tmp_path / "my-work"
    folder.mkdir()
    monkeypatch.chdir(folder)
    sub = load_submission(Path("."), load_assignment("phong").spec.files)
    assert not sub.complete
    assert all(p.message.endswith("in my-work/") for p in sub.problems), sub.problems
    assert not any(str(tmp_path) in p.message for p in sub.problems)  # the folder's name, not its path


def test_accented_names_keep_their_letters_in_ids(tmp_path):
    """`José Núñez` was `Jos__N__ez`: its letters, without their accents (and a hash of its own
    source, as every id that is not the name itself)."""
    from shadergrade.batch.intake import _safe_id

    assert _safe_id("José Núñez") == "Jose_Nunez" and _safe_id("Søren Straße") == "Soren_Strasse"
    assert _safe_id("Zoë-Ann O'Brien") == "Zoe-Ann_O_Brien" and _safe_id("张伟") == "student"
    root = tmp_path / "class"
    hand_in(root / "José Núñez", "", "jose")
    [entry], _ = discover(root, tmp_path / "w")
    assert re.fullmatch(r"Jose_Nunez-[0-9a-f]{6}", entry.student), entry.student
