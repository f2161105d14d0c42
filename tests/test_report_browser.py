"""The class report in a real headless browser: it loads from the file system, sorts, shows images."""

from __future__ import annotations

import shutil
import subprocess
import sys

from conftest import ROOT, SUBMISSIONS, browse

# Sort by score both ways with real clicks, then load every image (the page loads them lazily, as
# a reader scrolls) and say which failed.
SORT_AND_LOAD = """
  var names = function () { return Array.from(document.querySelectorAll("#students tbody tr"))
      .map(function (tr) { return tr.cells[0].textContent; }); };
  var th = document.querySelectorAll("#students th")[1];
  th.click(); var asc = names();
  th.click(); var desc = names();
  var lazy = Array.from(document.images).filter(function (i) { return i.loading === "lazy"; }).length;
  loadImages(function (n, broken) { report({asc: asc, desc: desc, images: n, lazy: lazy, broken: broken}); });
"""


def test_the_report_loads_sorts_and_shows_its_images_in_chromium(chromium, session, tmp_path):
    root = tmp_path / "class"
    for fixture in ("correct_gl120", "reflect_sign_flipped", "compile_error_vec4_to_vec3"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    out = tmp_path / "report"
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "batch", str(root), "--out", str(out), "--jobs", "2"],
                          capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert proc.returncode == 0, proc.stderr
    probe = browse(chromium, out / "index.html", tmp_path, SORT_AND_LOAD)
    assert probe["asc"] == ["compile_error_vec4_to_vec3", "reflect_sign_flipped", "correct_gl120"]
    assert probe["desc"] == list(reversed(probe["asc"]))
    assert probe["images"] == 3 * 8 * 2 and probe["broken"] == 0  # two graded students, eight scenes each
    assert probe["lazy"] == probe["images"]  # a class of hundreds does not load thousands of pictures at once


def test_rebuilt_and_merged_reports_show_their_images_wherever_out_is(chromium, session, tmp_path):
    root = tmp_path / "class"
    for fixture in ("correct_gl120", "reflect_sign_flipped", "light_moved_by_model_matrix"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    sg = [sys.executable, "-m", "shadergrade"]
    shards = []
    for k in (1, 2):
        shard = tmp_path / f"shard{k}"
        proc = subprocess.run([*sg, "batch", str(root), "--out", str(shard), "--jobs", "1", "--shard", f"{k}/2"],
                              capture_output=True, text=True, cwd=ROOT, timeout=600)
        assert proc.returncode == 0, proc.stderr
        shards.append(shard)
    elsewhere = tmp_path / "somewhere" / "else"
    rebuilt = subprocess.run([*sg, "report", str(shards[0] / "results.jsonl"), "--out", str(elsewhere / "rebuilt")],
                             capture_output=True, text=True, cwd=ROOT, timeout=300)
    merged = subprocess.run([*sg, "merge", *map(str, shards), "--out", str(elsewhere / "merged")],
                            capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert rebuilt.returncode == merged.returncode == 0, rebuilt.stderr + merged.stderr
    shard_students = len((shards[0] / "results.jsonl").read_text().splitlines())
    for folder, students in ((elsewhere / "rebuilt", shard_students), (elsewhere / "merged", 3)):
        seen = browse(chromium, folder / "index.html", tmp_path, SORT_AND_LOAD)
        assert seen["images"] == students * 8 * 3 and seen["broken"] == 0, (folder, seen)  # three a scene
