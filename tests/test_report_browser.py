"""The class report in a real headless browser: it loads from the file system, sorts, shows images."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import CHROMIUM, ROOT, SUBMISSIONS

# Injected into a copy of the page (beside it, so relative image paths still resolve): sort by
# score both ways with real clicks, then load every image (the page loads them lazily, as a
# reader scrolls) and report which failed.
PROBE = """<script>
window.addEventListener("load", function () {
  var names = function () { return Array.from(document.querySelectorAll("#students tbody tr"))
      .map(function (tr) { return tr.cells[0].textContent; }); };
  var th = document.querySelectorAll("#students th")[1];
  th.click(); var asc = names();
  th.click(); var desc = names();
  var imgs = Array.from(document.images);
  var lazy = imgs.filter(function (i) { return i.loading === "lazy"; }).length;
  imgs.forEach(function (i) { i.loading = "eager"; });
  Promise.all(imgs.map(function (i) {
    return new Promise(function (done) {
      if (i.complete) { done(i.naturalWidth > 0); return; }
      i.addEventListener("load", function () { done(i.naturalWidth > 0); });
      i.addEventListener("error", function () { done(false); });
    });
  })).then(function (ok) {
    var out = document.createElement("pre"); out.id = "probe";
    out.textContent = JSON.stringify({asc: asc, desc: desc, images: imgs.length, lazy: lazy,
        broken: ok.filter(function (x) { return !x; }).length});
    document.body.appendChild(out);
  });
});
</script>"""


@pytest.fixture(scope="module")
def chromium() -> str:
    if CHROMIUM is None:
        if os.environ.get("CI"):
            pytest.fail("CI is set but Chromium is missing: run `bash .ci/setup.sh --test`", pytrace=False)
        pytest.skip("no Chromium here (bash .ci/setup.sh --test installs it)")
    return CHROMIUM


def test_the_report_loads_sorts_and_shows_its_images_in_chromium(chromium, renderer, tmp_path):
    root = tmp_path / "class"
    for fixture in ("correct_gl120", "reflect_sign_flipped", "compile_error_vec4_to_vec3"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    out = tmp_path / "report"
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "batch", str(root), "--out", str(out), "--jobs", "2"],
                          capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert proc.returncode == 0, proc.stderr
    page = out / "probe.html"
    page.write_text((out / "index.html").read_text().replace("</body>", PROBE + "</body>"))
    dom = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                          "--disable-background-networking", "--disable-component-update", "--disable-sync",
                          f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000",
                          "--dump-dom", page.as_uri()], capture_output=True, text=True, timeout=120).stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom)
    assert found, dom[-2000:]
    probe = json.loads(found.group(1).replace("&quot;", '"'))
    assert probe["asc"] == ["compile_error_vec4_to_vec3", "reflect_sign_flipped", "correct_gl120"]
    assert probe["desc"] == list(reversed(probe["asc"]))
    assert probe["images"] == 3 * 8 * 2 and probe["broken"] == 0  # two graded students, eight scenes each
    assert probe["lazy"] == probe["images"]  # a class of hundreds does not load thousands of pictures at once


def _probe(chromium: str, page, tmp_path) -> dict:
    probe_page = page.parent / "probe.html"
    probe_page.write_text(page.read_text().replace("</body>", PROBE + "</body>"))
    dom = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                          "--disable-background-networking", "--disable-component-update", "--disable-sync",
                          f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000",
                          "--dump-dom", probe_page.as_uri()], capture_output=True, text=True, timeout=120).stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom)
    assert found, dom[-2000:]
    return json.loads(found.group(1).replace("&quot;", '"'))


def test_rebuilt_and_merged_reports_show_their_images_wherever_out_is(chromium, renderer, tmp_path):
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
        seen = _probe(chromium, folder / "index.html", tmp_path)
        assert seen["images"] == students * 8 * 3 and seen["broken"] == 0, (folder, seen)  # three a scene
