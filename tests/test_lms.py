"""The LMS round trip: the bulk downloads of Canvas, Moodle and Blackboard are recognised, grades.csv
keeps who each student is in the LMS, `batch --feedback` writes a page per student to hand back,
and the report flags alike submissions for the instructor.

The file names follow each LMS's own conventions:
- Canvas: `lastfirst[_LATE]_USERID_ATTACHMENTID_file`.
- Moodle, "Download all submissions" (mod/assign/locallib.php, download_submissions): the prefix
  is the full name with its underscores made spaces, then `_PARTICIPANTID`; then
  `_assignsubmission_file_` and the file, either as a folder (`PREFIX_assignsubmission_file_/`)
  or flat; online text comes as `PREFIX_assignsubmission_onlinetext_`.
- Blackboard Learn, "Assignment File Download": `ASSIGNMENT_USER_attempt_YYYY-MM-DD-HH-MM-SS_file`
  and the attempt's receipt `ASSIGNMENT_USER_attempt_YYYY-MM-DD-HH-MM-SS.txt`.
"""

from __future__ import annotations

import csv
import io
import json
import re
import shutil

import pytest

from conftest import CHROMIUM, ROOT, SUBMISSIONS, browse
from conftest import cli as run

pytestmark = pytest.mark.usefixtures("session")


def lms_class(root):
    root.mkdir(parents=True)

    def put(fixture: str, name: str) -> None:
        for f in sorted((SUBMISSIONS / fixture).iterdir()):
            shutil.copy(f, root / name.format(file=f.name))

    put("correct_gl120", "doejane_12345_67890_{file}")  # Canvas
    put("reflect_sign_flipped", "roesam_LATE_22222_33333_{file}")
    moodle = root / "Ann Lee_1000001_assignsubmission_file_"  # Moodle, in folders
    moodle.mkdir()
    for f in (SUBMISSIONS / "correct_gl120").iterdir():
        shutil.copy(f, moodle / f.name)
    (root / "Ann Lee_1000001_assignsubmission_onlinetext_").mkdir()
    (root / "Ann Lee_1000001_assignsubmission_onlinetext_" / "onlinetext.html").write_text("<p>done</p>")
    put("shininess_ignored", "Bo Chen_1000002_assignsubmission_file_{file}")  # Moodle, flat
    # Blackboard: a broken first attempt, a correct later one, and their receipts
    put("compile_error_vec4_to_vec3", "Lab 3_kwu_attempt_2024-03-01-09-00-00_{file}")
    put("correct_gl120", "Lab 3_kwu_attempt_2024-03-02-18-30-05_{file}")
    for when in ("2024-03-01-09-00-00", "2024-03-02-18-30-05"):
        (root / f"Lab 3_kwu_attempt_{when}.txt").write_text("Name: Kim Wu (kwu)\nAssignment: Lab 3\n")
    return root


def test_each_lms_download_is_graded_and_grades_csv_says_who_is_who(tmp_path):
    out, feedback = tmp_path / "report", tmp_path / "feedback"
    proc = run("batch", str(lms_class(tmp_path / "class")), "--out", str(out), "--jobs", "2",
               "--feedback", str(feedback), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = {r["student"]: r for r in csv.DictReader(io.StringIO((out / "grades.csv").read_text()))}
    # Canvas students by their user id; no online text student
    assert set(rows) == {"doejane_12345", "roesam_22222", "Ann_Lee_1000001", "Bo_Chen_1000002", "kwu"}
    who = {s: (r["lms"], r["lms_user_id"], r["lms_submission_id"], r["late"], r["lms_name"]) for s, r in rows.items()}
    assert who["doejane_12345"] == ("canvas", "12345", "67890", "False", "doejane")
    assert who["roesam_22222"] == ("canvas", "22222", "33333", "True", "roesam")
    assert who["Ann_Lee_1000001"] == ("moodle", "1000001", "", "False", "Ann Lee")
    assert who["Bo_Chen_1000002"] == ("moodle", "1000002", "", "False", "Bo Chen")
    assert who["kwu"] == ("blackboard", "kwu", "2024-03-02-18-30-05", "False", "")
    assert rows["kwu"]["percent"] == "100.0"  # the latest attempt, not the broken first one
    assert rows["Ann_Lee_1000001"]["percent"] == "100.0" and rows["roesam_22222"]["status"] != "pass"
    assert "graded the latest of 2 attempts" in proc.stderr
    lines = [json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()]
    assert {x["student"]: x["lms"]["lms"] for x in lines}["kwu"] == "blackboard"

    rebuilt = tmp_path / "rebuilt"  # from the JSONL alone: the same columns
    assert run("report", str(out / "results.jsonl"), "--out", str(rebuilt), cwd=tmp_path).returncode == 0
    assert (rebuilt / "grades.csv").read_text() == (out / "grades.csv").read_text()

    pages = sorted(p.name for p in feedback.iterdir())
    assert pages == sorted(f"{s}.html" for s in rows)
    page = (feedback / "kwu.html").read_text()
    sources = re.findall(r'<img src="([^"]*)"', page)
    assert len(sources) == 3 * 8 and all(s.startswith("data:image/png;base64,") for s in sources)  # self-contained
    assert "80/80 points" in page
    # the student's id, never the folder on the instructor's machine it was graded in
    assert str(tmp_path) not in page and "<code>kwu</code>" in page
    if CHROMIUM:  # it opens on its own, anywhere: copy it alone elsewhere and look (CI has Chromium)
        alone = tmp_path / "elsewhere" / "kwu.html"
        alone.parent.mkdir()
        shutil.copy(feedback / "kwu.html", alone)
        seen = browse(CHROMIUM, alone, tmp_path, "loadImages(function (n, broken) { report({n: n, broken: broken, "
                                                 "text: document.body.innerText}); });")
        assert seen["n"] == 3 * 8 and seen["broken"] == 0 and "80/80 points" in seen["text"]


def test_a_line_with_a_forged_lms_identity_is_skipped_with_a_warning(tmp_path):
    from shadergrade.batch.rows import problem

    line = {"schema": "shadergrade.batch/1", "student": "x", "error": "e", "lms": {"lms": "evil", "user_id": "1"}}
    assert problem(line) == "`lms.lms`: 'evil' is not 'canvas' or 'moodle' or 'blackboard'"
    line["lms"] = {"lms": "canvas", "user_id": 1, "submission_id": "", "late": False, "name": "x"}
    assert problem(line) == "`lms.user_id`: 1 is not text"
    line["lms"] = {"lms": "canvas", "user_id": "1", "submission_id": "", "late": False, "name": "x"}
    assert problem(line) is None


def test_alike_submissions_and_copies_of_the_reference_or_template_are_flagged_and_grades_unchanged(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.reference import Model, reference_sources, variants

    root = tmp_path / "class"
    root.mkdir()
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "ana")
    renamed = root / "ben"  # ana's shaders with every name changed, comments and spacing redone
    renamed.mkdir()
    for f in (SUBMISSIONS / "correct_gl120").iterdir():
        text = f.read_text()
        for old, new in (("normal", "nrm"), ("lightDir", "toLight"), ("spec", "hi"), ("diff", "lam")):
            text = re.sub(rf"\b{old}\b", new, text)
        text = "// my own work\n" + re.sub(r"[ \t]+", "  ", text)
        (renamed / f.name).write_text(text)
    shutil.copytree(SUBMISSIONS / "correct_gl330", root / "cam")  # another style: not flagged
    shutil.copytree(ROOT / "student_template", root / "dee",
                    ignore=shutil.ignore_patterns(".github", "*.md", "*.yaml"))
    copier = root / "eve"
    copier.mkdir()
    vs, fs = reference_sources(Model("phong"), variants(load_assignment("phong").spec)[0])
    (copier / "phong.vert").write_text(vs.text)
    (copier / "phong.frag").write_text(fs.text)
    out = tmp_path / "report"
    assert run("batch", str(root), "--out", str(out), "--jobs", "2", cwd=tmp_path).returncode == 0
    html = (out / "index.html").read_text()
    section = html.split('id="similarity"')[1].split("</table>")[0]
    flagged = re.findall(r"<tr><td>(.*?)</td>\s*<td>([\d.]+) % alike", section, re.S)
    said = [(re.sub(r"<[^>]+>", "", who).split(), float(pct)) for who, pct in flagged]
    assert (["ana", "and", "ben"], 100.0) in said  # renamed, recommented, respaced: the same code
    assert (["dee", "and", "the", "template,", "unchanged"], 100.0) in said
    assert (["eve", "and", "the", "reference", "shaders"], 100.0) in said
    assert not any("cam" in who for who, _ in said)
    grades = {r["student"]: r["points"] for r in csv.DictReader(io.StringIO((out / "grades.csv").read_text()))}
    assert grades["ana"] == grades["ben"] == grades["eve"] == "80"  # flags change no grade
    rebuilt = tmp_path / "rebuilt"  # a rebuild elsewhere keeps them
    assert run("report", str(out / "results.jsonl"), "--out", str(rebuilt), cwd=tmp_path).returncode == 0
    assert (rebuilt / "index.html").read_text().split('id="similarity"')[1].split("</table>")[0] == section
    shards = [tmp_path / f"shard{k}" for k in (1, 2)]  # and shards, merged, compare the whole class
    for k, shard in enumerate(shards, 1):
        assert run("batch", str(root), "--out", str(shard), "--jobs", "1", "--shard", f"{k}/2",
                   cwd=tmp_path).returncode == 0
    assert run("merge", *map(str, shards), "--out", str(tmp_path / "merged"), cwd=tmp_path).returncode == 0
    merged = (tmp_path / "merged" / "index.html").read_text()
    assert merged.split('id="similarity"')[1].split("</table>")[0] == section
