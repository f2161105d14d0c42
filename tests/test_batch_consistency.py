"""Resume, merge and report agree (issue 23, point 8)."""

from __future__ import annotations

import csv
import io
import json
import random
import shutil

import pytest

from conftest import SUBMISSIONS, cli, edited_phong

pytestmark = pytest.mark.usefixtures("session")


def two_students(root):
    for name, fixture in (("ann", "correct_gl120"), ("ben", "reflect_sign_flipped")):
        shutil.copytree(SUBMISSIONS / fixture, root / name)
    return root


def test_resume_with_another_assignment_refuses_and_says_why(tmp_path):
    root = two_students(tmp_path / "class")
    out = tmp_path / "out"
    assert cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", cwd=tmp_path).returncode == 0
    before = (out / "results.jsonl").read_text()
    other = cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume",
                "--assignment", "gouraud", cwd=tmp_path)
    assert other.returncode == 2 and "graded against `phong`" in other.stderr and "not against this `gouraud`" \
        in other.stderr, other.stderr
    copy_ = edited_phong(tmp_path / "phong-copy", "08-flat-cube.yaml", "points: 10", "points: 11")
    edited = cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume",
                 "--assignment", str(copy_), cwd=tmp_path)
    assert edited.returncode == 2 and "`phong` with other files" in edited.stderr, edited.stderr
    assert (out / "results.jsonl").read_text() == before  # nothing added to the other assignment's results
    same = cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume", cwd=tmp_path)
    assert same.returncode == 0 and "(2 already done)" in same.stdout


def test_merge_takes_a_shard_that_resume_repaired(tmp_path):
    root = two_students(tmp_path / "class")
    shards = [tmp_path / f"shard{k}" for k in (1, 2)]
    for k, shard in enumerate(shards, 1):
        assert cli("batch", str(root), "--out", str(shard), "--shard", f"{k}/2", "--jobs", "1", "--no-images",
                   cwd=tmp_path).returncode == 0
    # one shard's student was not graded at first (a fault), then graded by --resume: two lines
    jsonl = next(s / "results.jsonl" for s in shards if (s / "results.jsonl").read_text().strip())
    good = jsonl.read_text().splitlines()[0]
    student = json.loads(good)["student"]
    failed = json.dumps({"schema": "shadergrade.batch/1", "student": student, "error": "KeyError: a bug"})
    jsonl.write_text(failed + "\n" + good + "\n")
    merged = tmp_path / "merged"
    proc = cli("merge", *map(str, shards), "--out", str(merged), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = {r["student"]: r for r in csv.DictReader(io.StringIO((merged / "grades.csv").read_text()))}
    assert set(rows) == {"ann", "ben"} and rows[student]["status"] != "not graded"


def _leaves(value, path=()):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _leaves(v, (*path, i))
    if path:
        yield path


def _set(doc, path, value):
    for key in path[:-1]:
        doc = doc[key]
    doc[path[-1]] = value


def test_report_skips_lines_with_a_wrong_type_anywhere_and_never_crashes(tmp_path):
    root = two_students(tmp_path / "class")
    out = tmp_path / "out"
    assert cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", cwd=tmp_path).returncode == 0
    raw = (out / "results.jsonl").read_text().splitlines()
    lines = [json.loads(x) for x in raw]
    wrong = [None, "text", -1, 1e300, True, [], {}, [1, "a"], {"kind": 1, "params": []}]
    mutated = []
    rng = random.Random(23)
    for text, line in zip(raw, lines, strict=True):
        for path in _leaves(line):
            if path[0] in ("schema", "student"):
                continue
            for value in rng.sample(wrong, 3):
                bad = json.loads(text)  # a fresh copy, in a third of copy.deepcopy's time
                _set(bad, path, value)
                bad["student"] = f"m{len(mutated)}"
                if path != ("source",):  # a source of its own: a later line of a source replaces its earlier id's
                    bad["source"] = f"m{len(mutated)}/"
                mutated.append(bad)
    assert len(mutated) > 1000
    tampered = tmp_path / "tampered.jsonl"
    tampered.write_text("".join(json.dumps(m) + "\n" for m in [*lines, *mutated]))
    proc = cli("report", str(tampered), "--out", str(tmp_path / "rebuilt"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    skipped = proc.stderr.count("; skipped")
    rows = list(csv.DictReader(io.StringIO((tmp_path / "rebuilt" / "grades.csv").read_text())))
    assert skipped + len(rows) == len(lines) + len(mutated)  # every line: in the report, or told why not
    assert {"ann", "ben"} <= {r["student"] for r in rows}
    assert skipped > 0.3 * len(mutated)


def test_a_scene_worth_more_points_than_a_report_reads_is_refused_at_load(tmp_path):
    course = edited_phong(tmp_path / "course", "08-flat-cube.yaml", "points: 10", "points: 2e12")
    proc = cli("grade", str(SUBMISSIONS / "correct_gl120"), "--assignment", str(course), cwd=tmp_path)
    assert proc.returncode == 2 and "08-flat-cube.yaml line" in proc.stderr and "`points`" in proc.stderr
