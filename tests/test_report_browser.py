"""The class report in a real headless browser: it loads from the file system, sorts (from the
keyboard too), shows images, and axe-core finds no serious accessibility violations on it or on
a single submission's page."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

from conftest import AXE_PROBE, ROOT, SUBMISSIONS, browse

# Sort by score both ways with real clicks, then load every image (the page loads them lazily, as
# a reader scrolls) and say which failed.
SORT_AND_LOAD = """
  var names = function () { return Array.from(document.querySelectorAll("#students tbody tr"))
      .map(function (tr) { return tr.cells[0].textContent; }); };
  var th = document.querySelectorAll("#students th")[1];
  th.click(); var asc = names();
  th.click(); var desc = names();
  // from the keyboard: each header holds a native button, which takes the focus (Tab) and which
  // Enter and Space press (HTML's activation behaviour of a button), as button.click() does here
  var buttons = Array.from(document.querySelectorAll("#students th > button"));
  var focusable = buttons.every(function (b) {
    b.focus(); return document.activeElement === b && b.tabIndex >= 0; });
  var student = buttons[0]; student.click(); var byName = names();
  var sorts = Array.from(document.querySelectorAll("#students th"))
      .map(function (h) { return h.getAttribute("aria-sort"); });
  var lazy = Array.from(document.images).filter(function (i) { return i.loading === "lazy"; }).length;
  loadImages(function (n, broken) { report({asc: asc, desc: desc, images: n, lazy: lazy, broken: broken,
    buttons: buttons.length, focusable: focusable, byName: byName, sorts: sorts}); });
"""


def pictures(jsonl) -> int:
    """The pictures a report shows of the lines of `jsonl`: three a scene, three more a term check that cost points."""
    n = 0
    for line in jsonl.read_text().splitlines():
        for c in json.loads(line)["result"]["cases"]:
            if c["artifacts"]:
                n += 3 * (1 + len(c["artifacts"].get("terms") or {}))
    return n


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
    # two graded students, eight scenes each, and the term checks that cost points
    assert probe["images"] == pictures(out / "results.jsonl") > 3 * 8 * 2 and probe["broken"] == 0
    assert probe["lazy"] == probe["images"]  # a class of hundreds does not load thousands of pictures at once
    assert probe["buttons"] == 5 and probe["focusable"]
    assert probe["byName"] == sorted(probe["asc"])
    assert probe["sorts"] == ["ascending", "none", "none", "none", "none"]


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
    for folder, jsonl in ((elsewhere / "rebuilt", shards[0] / "results.jsonl"),
                          (elsewhere / "merged", elsewhere / "merged" / "results.jsonl")):
        seen = browse(chromium, folder / "index.html", tmp_path, SORT_AND_LOAD)
        assert seen["images"] == pictures(jsonl) and seen["broken"] == 0, (folder, seen)


def test_axe_finds_no_serious_violations_on_the_class_report_or_a_submissions_page(chromium, axe, session, tmp_path):
    """axe-core's rules (WCAG 2.x A and AA, and its best practices) in Chromium: none of impact
    serious or critical, on the batch report and on `grade --out`'s page, each with failing and
    erroring students, term pictures and the legend."""
    root = tmp_path / "class"
    for fixture in ("correct_gl120", "reflect_sign_flipped", "compile_error_vec4_to_vec3"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    out = tmp_path / "report"
    sg = [sys.executable, "-m", "shadergrade"]
    proc = subprocess.run([*sg, "batch", str(root), "--out", str(out), "--jobs", "2"], capture_output=True, text=True,
                          cwd=ROOT, timeout=600)
    assert proc.returncode == 0, proc.stderr
    single = tmp_path / "single"
    subprocess.run([*sg, "grade", str(SUBMISSIONS / "reflect_sign_flipped"), "--out", str(single)],
                   capture_output=True, text=True, cwd=ROOT, timeout=300)
    for page in (out / "index.html", single / "index.html"):
        seen = browse(chromium, page, tmp_path, AXE_PROBE, extra_js=axe)
        assert seen["violations"] == [], (page, seen["violations"])
