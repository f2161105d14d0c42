"""The one place that creates a GL context for the tests (as moderngl's own suite does).

GL tests never skip silently in CI: with CI set and no EGL, they fail loudly.
"""

from __future__ import annotations

import atexit
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import pytest

from shadergrade.assignment import Assignment, load_assignment
from shadergrade.errors import GLEnvironmentError
from shadergrade.reference import Model, Variant, reference_sources, variants
from shadergrade.results import CaseResult, GradeResult, Phrase
from shadergrade.submission import load_submission


def _fresh_folder(variable: str, prefix: str) -> None:
    """Point `variable` at a new folder unless the caller chose one; the process that made it
    removes it when it ends (xdist's workers inherit the variable, so only the controller makes
    one): a run of the suite fills about 1 GB of caches, which must not pile up in /tmp."""
    if variable not in os.environ:
        os.environ[variable] = folder = tempfile.mkdtemp(prefix=prefix)
        atexit.register(shutil.rmtree, folder, ignore_errors=True)


# Caches live in a fresh folder per test run, so no test depends on what an earlier run left ...
_fresh_folder("SHADERGRADE_CACHE", "shadergrade-cache-")
# ... and the key that signs them (cache/store.py's _secret) too, not the user's own
_fresh_folder("XDG_CONFIG_HOME", "shadergrade-config-")

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")  # for the pages' tests
AXE = ROOT / ".venv" / "node" / "node_modules" / "axe-core" / "axe.min.js"  # .ci/setup.sh --test installs it
FIXTURES = Path(__file__).resolve().parent / "fixtures"
SUBMISSIONS = FIXTURES / "submissions"
ASSIGNMENTS = ("phong", "gouraud", "phong-diffuse", "gouraud-diffuse", "course2013-phong", "course2013-gouraud-diffuse",
               "course2015-phong", "angel-phong", "angel-gouraud", "learnopengl-phong",
               "learnopengl-multiple-lights", "course2015-gouraud", "angel-phong-reflect", "learnopengl-basic")
ASSIGNMENT_FIXTURES = FIXTURES / "assignments"


GL_FIXTURES = {"session", "grade"}


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Every test that renders through the real GL stack carries the `gl` marker, so `pytest -m
    "not gl"` runs the rest anywhere, without EGL."""
    for item in items:
        if GL_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.gl)


@pytest.fixture(scope="session")
def session():
    from shadergrade.gl.context import GLContext
    from shadergrade.grading.session import Session

    try:
        gl = GLContext.get()
    except GLEnvironmentError as exc:
        if os.environ.get("CI"):
            pytest.fail(f"CI is set but headless GL is unavailable: {exc}", pytrace=False)
        pytest.skip(f"no headless GL here: {exc}")
    return Session(gl)


@pytest.fixture(scope="session")
def assignments() -> dict[str, Assignment]:
    return {name: load_assignment(name) for name in ASSIGNMENTS}


@pytest.fixture(scope="session")
def grade(session, assignments) -> Callable[..., GradeResult]:
    """Grade a folder in this process, sharing one context and one reference cache. A fixture
    submission on a shipped assignment is graded once a session: both are read-only, and the
    result is frozen (the tests that grade a fixture again would only render it again)."""
    from shadergrade.grading.worker import grade_inline

    graded: dict[tuple[str, str], GradeResult] = {}

    def run(folder: Path | str, assignment: str | Path = "phong") -> GradeResult:
        a = assignments[assignment] if assignment in assignments else load_assignment(assignment)
        folder = Path(folder)
        if not folder.is_absolute():
            folder = SUBMISSIONS / folder
        key = (str(folder), str(assignment))
        if key in graded:
            return graded[key]
        result, _ = grade_inline(a, load_submission(folder, a.spec.files), session=session)
        if folder.parent == SUBMISSIONS and assignment in assignments:
            graded[key] = result
        return result

    return run


def phrases(case: CaseResult) -> list[Phrase]:
    """Every phrase a case says, its reason first, with the phrases inside them (an unlit render's
    causes): what tests assert, rather than the words (report/words.py has one words test a kind)."""
    out: list[Phrase] = []

    def walk(p: Phrase) -> None:
        out.append(p)
        for _, v in p.params:
            for x in v if isinstance(v, tuple) else (v,):
                if isinstance(x, Phrase):
                    walk(x)

    for p in (case.why, *case.details):
        if p is not None:
            walk(p)
    return out


def says(case: CaseResult, kind: str, /, **params: object) -> bool:
    """Whether the case says a phrase of `kind` with these parameters (a name in a tuple of names
    counts as given: `says(c, "unset-values", names="lampColour")`)."""
    def fits(p: Phrase) -> bool:
        for k, want in params.items():
            got = p.get(k)
            if not (got == want or (isinstance(got, tuple) and not isinstance(want, tuple) and want in got)):
                return False
        return True

    return any(p.kind == kind and fits(p) for p in phrases(case))


def write_reference(folder: Path, assignment: Assignment, variant: Variant | None = None) -> Path:
    """The reference shaders laid out as a student submission of `assignment`."""
    variant = variant or variants(assignment.spec)[0]
    vs, fs = reference_sources(Model.of(assignment.spec), variant)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / assignment.spec.files.vertex[0]).write_text(vs.text)
    (folder / assignment.spec.files.fragment[0]).write_text(fs.text)
    return folder


def edited_phong(dest: Path, scene: str | None = None, old: str = "", new: str = "") -> Path:
    """A copy of the shipped phong assignment, with one replacement in one scene file."""
    shutil.copytree(ROOT / "cases" / "phong", dest)
    if scene:
        path = dest / "scenes" / scene
        text = path.read_text()
        assert old in text, (scene, old)
        path.write_text(text.replace(old, new))
    return dest


def copy_submission(name: str, dest: Path) -> Path:
    shutil.copytree(SUBMISSIONS / name, dest)
    return dest


def process_alive(pid: int) -> bool:
    """Running, or at least not a zombie waiting to be reaped (Linux /proc)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def cli(*args: str, cwd: Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    """`python -m shadergrade ARGS` in `cwd`, with no traceback allowed."""
    proc = subprocess.run([sys.executable, "-m", "shadergrade", *args], capture_output=True, text=True, cwd=cwd,
                          env={**os.environ, "NO_COLOR": "1", **(env or {})}, timeout=300)
    assert "Traceback" not in proc.stdout + proc.stderr, proc.stderr
    return proc


def student_repo(tmp_path: Path, fixture: str | None = None, assignment: str = "phong") -> Path:
    """A repository made from the template, with a fixture's shaders in it."""
    repo = tmp_path / "repo"
    shutil.copytree(ROOT / "student_template", repo)
    if fixture:
        for f in (SUBMISSIONS / fixture).iterdir():
            shutil.copy(f, repo / f.name)
    (repo / "shadergrade.yaml").write_text(f"assignment: {assignment}\n")
    return repo


def actions_env(tmp_path: Path, repo: Path) -> dict[str, str]:
    return {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
            "GITHUB_OUTPUT": str(tmp_path / "output.txt"), "GITHUB_WORKSPACE": str(repo)}


# A page in headless Chromium: `browse` injects a probe script into a copy beside the page (so
# relative paths resolve as they would), loads it from the file system and returns what the
# probe reported. IMAGES_JS gives the probes `loadImages` (every image loaded now: how many, how
# many broken) and `report` (the result, as JSON in <pre id="probe">).
IMAGES_JS = """
function loadImages(done) {
  var imgs = Array.from(document.images);
  imgs.forEach(function (i) { i.loading = "eager"; });
  Promise.all(imgs.map(function (i) {
    return new Promise(function (ok) {
      if (i.complete) { ok(i.naturalWidth > 0); return; }
      i.addEventListener("load", function () { ok(i.naturalWidth > 0); });
      i.addEventListener("error", function () { ok(false); });
    });
  })).then(function (loaded) { done(imgs.length, loaded.filter(function (x) { return !x; }).length); });
}
function report(data) {
  var out = document.createElement("pre"); out.id = "probe"; out.textContent = JSON.stringify(data);
  document.body.appendChild(out);
}
"""


@pytest.fixture(scope="session")
def chromium() -> str:
    if CHROMIUM is None:
        if os.environ.get("CI"):
            pytest.fail("CI is set but Chromium is missing: run `bash .ci/setup.sh --test`", pytrace=False)
        pytest.skip("no Chromium here (bash .ci/setup.sh --test installs it)")
    return CHROMIUM


@pytest.fixture(scope="session")
def wheel(tmp_path_factory) -> Path:
    """shadergrade's wheel, built once a session from this source tree (without its dependencies)."""
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(ROOT)],
                   check=True, timeout=300)
    [whl] = out.glob("shadergrade-*.whl")
    return whl


@pytest.fixture(scope="session")
def axe() -> str:
    """axe-core's script, to run in the page (the pages' accessibility tests)."""
    if not AXE.is_file():
        if os.environ.get("CI"):
            pytest.fail("CI is set but axe-core is missing: run `bash .ci/setup.sh --test`", pytrace=False)
        pytest.skip("no axe-core here (bash .ci/setup.sh --test installs it)")
    text = AXE.read_text(encoding="utf-8")
    assert "</script" not in text  # it goes inline into the page
    return text


# axe-core's run (axe.run: https://github.com/dequelabs/axe-core/blob/develop/doc/API.md), its
# violations of impact serious or critical (the probe's own <pre> is added after it has run)
AXE_PROBE = """
  axe.run(document, {resultTypes: ["violations"]}).then(function (r) {
    report({violations: r.violations.filter(function (v) { return v.impact === "serious" || v.impact === "critical"; })
      .map(function (v) { return {id: v.id, impact: v.impact, help: v.help,
                                  nodes: v.nodes.slice(0, 3).map(function (n) { return n.html; })}; })});
  });
"""


def browse(chromium: str, page: Path, tmp_path: Path, script: str, extra_js: str = "") -> dict:
    import html
    import json
    import re

    probe = page.parent / "probe.html"
    probe.write_text(page.read_text().replace(
        "</body>", f'<script id="probe-script">{IMAGES_JS}{extra_js}\nwindow.addEventListener("load", function () '
                   f'{{ {script} }});</script></body>'))
    dom = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                          "--disable-background-networking", "--disable-component-update", "--disable-sync",
                          f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000",
                          "--dump-dom", probe.as_uri()], capture_output=True, text=True, timeout=120).stdout
    found = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
    assert found, dom[-2000:]
    return json.loads(html.unescape(found.group(1)))
