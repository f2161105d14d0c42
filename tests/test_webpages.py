"""WebGL hand-ins: shaders in an HTML page's <script type="x-shader/..."> elements (Angel's
textbook, its current edition) or in JavaScript template literals, graded as the same shaders
in files, every line number the page's own."""

from __future__ import annotations

import json

import pytest

from conftest import SUBMISSIONS, cli
from shadergrade.webpage import choose, shaders_in


def angel_page(vs: str, fs: str, *, ids: tuple[str, str] = ("vertex-shader", "fragment-shader")) -> str:
    """A page as Angel's examples are: the shaders in scripts, the application's JavaScript after."""
    return (f'<!DOCTYPE html>\n<html>\n<head>\n<meta charset="utf-8">\n<title>Shaded sphere</title>\n'
            f'<script id="{ids[0]}" type="x-shader/x-vertex">\n{vs}</script>\n\n'
            f'<script id="{ids[1]}" type="x-shader/x-fragment">\n{fs}</script>\n\n'
            '<script type="text/javascript" src="../Common/initShaders.js"></script>\n'
            '<script type="text/javascript">\nvar program = initShaders(gl, "vertex-shader", "fragment-shader");\n'
            'var msg = `not a shader: ${program}`;\n</script>\n</head>\n'
            '<body><canvas id="gl-canvas" width="512" height="512"></canvas></body>\n</html>\n')


def sources(fixture: str) -> tuple[str, str]:
    return ((SUBMISSIONS / fixture / "vshader.glsl").read_text(), (SUBMISSIONS / fixture / "fshader.glsl").read_text())


def test_a_webgl_page_is_graded_as_its_shaders_in_files_are(grade, tmp_path):
    folder = tmp_path / "page"
    folder.mkdir()
    (folder / "shadedSphere.html").write_text(angel_page(*sources("angel_phong_webgl1")))
    result = grade(folder, "angel-phong")
    files = grade("angel_phong_webgl1", "angel-phong")
    assert result.errors == () and result.score == files.score == 1.0
    assert [c.points for c in result.cases] == [c.points for c in files.cases]
    assert 'used the <script id="vertex-shader"> in shadedSphere.html (line 6) as the vertex shader' in result.notes
    assert any(n.startswith('used the <script id="fragment-shader"> in shadedSphere.html') for n in result.notes)


def test_shaders_in_javascript_template_literals_are_graded_with_the_files_lines(grade, tmp_path):
    vs, fs = sources("angel_phong_es300")
    folder = tmp_path / "js"
    folder.mkdir()
    (folder / "main.js").write_text(
        "'use strict';\n// the shaders\nconst vsSource = `" + vs + "`;\n\nconst fsSource =\n  `" + fs + "`;\n"
        "const label = `frame ${n}`;\ngl.shaderSource(vs, vsSource);\n")
    result = grade(folder, "angel-phong")
    assert result.errors == () and result.score == grade("angel_phong_es300", "angel-phong").score == 1.0
    assert "used the template literal `vsSource` in main.js (line 3) as the vertex shader" in result.notes


@pytest.mark.gl  # the CLI renders, in its own process
@pytest.mark.subprocess
def test_an_error_in_a_page_is_told_at_the_pages_own_line(tmp_path):
    vs, fs = sources("angel_phong_webgl1")
    assert "E = -pos;" in vs
    folder = tmp_path / "page"
    folder.mkdir()
    page = angel_page(vs.replace("E = -pos;", "E = -pos"), fs)  # a semicolon missing
    (folder / "index.html").write_text(page)
    line = next(i for i, t in enumerate(page.splitlines(), 1) if "E = -pos" in t)
    proc = cli("grade", str(folder), "--assignment", "angel-phong", "--json", cwd=tmp_path)
    assert proc.returncode == 1
    errors = json.loads(proc.stdout)["errors"]
    assert errors and {(e["file"], e["kind"]) for e in errors} == {("index.html", "compile")}
    assert min(e["line"] for e in errors) in (line, line + 1)  # the statement's line, or where the parser stops


def test_several_pairs_are_chosen_by_the_assignments_names_or_asked_about():
    vs, fs = sources("angel_phong_webgl1")
    two = (angel_page(vs, fs, ids=("gouraud-vertex-shader", "gouraud-fragment-shader"))
           + angel_page(vs, fs, ids=("phong-vertex-shader", "phong-fragment-shader")))
    found = [("page.html", e) for e in shaders_in("page.html", two)]
    assert [(e.stage, e.id) for _, e in found] == [
        ("vertex", "gouraud-vertex-shader"), ("fragment", "gouraud-fragment-shader"),
        ("vertex", "phong-vertex-shader"), ("fragment", "phong-fragment-shader")]
    chosen, note = choose(found, "vertex", ("phong.vert", "shader.vert"))  # the stem `phong` picks
    assert chosen is not None and chosen[1].id == "phong-vertex-shader"
    chosen, _ = choose(found, "vertex", ("#gouraud-vertex-shader", "vshader.glsl"))  # an #id the assignment names
    assert chosen is not None and chosen[1].id == "gouraud-vertex-shader"
    chosen, why = choose(found, "vertex", ("vshader.glsl",))
    assert chosen is None and why is not None and why.startswith("several vertex shaders (")
    assert "keep only the one to grade, or save it as vshader.glsl" in why


@pytest.mark.parametrize("page", [
    '<script id="\u202evertex" type="x-shader/x-vertex">void main() { gl_Position = vec4(0.0); }</script>',
    "<script type='x-shader/x-fragment'>void main() { gl_FragColor = vec4(1.0); }",  # never closed
    "<script type=x-shader/x-vertex><!-- </script> -->" + "<" * 5000,
    "\x00\xff<scr" + "ipt>" * 3000,
    "<script type=\"x-shader/x-vertex\">" + "void main() {}" * 1000 + "</script>" * 2,
])
def test_a_hostile_page_gives_shaders_or_none_never_a_crash(page, tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    found = shaders_in("p.html", page)
    assert all(e.stage in ("vertex", "fragment") for e in found)
    folder = tmp_path / "s"
    folder.mkdir()
    (folder / "p.html").write_text(page, encoding="utf-8", errors="surrogateescape")
    sub = load_submission(folder, load_assignment("angel-phong").spec.files)
    assert all("\u202e" not in n for n in sub.notes)  # a right-to-left override from the page is escaped
    assert sub.problems or sub.complete


def test_a_page_without_shaders_says_what_was_looked_for(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    folder = tmp_path / "s"
    folder.mkdir()
    (folder / "index.html").write_text("<html><body><p>my report</p></body></html>")
    sub = load_submission(folder, load_assignment("angel-phong").spec.files)
    assert not sub.complete and {p.kind for p in sub.problems} == {"input"}
    assert [(p.file, p.message.split(":")[0]) for p in sub.problems] == [
        ("vshader.glsl", "no vertex shader found"), ("fshader.glsl", "no fragment shader found")]


@pytest.mark.gl  # the CLI renders, in its own process
@pytest.mark.subprocess
def test_a_class_of_pages_and_files_is_batch_graded_alike(tmp_path):
    import csv
    import io
    import shutil

    root = tmp_path / "class"
    (root / "ann").mkdir(parents=True)
    (root / "ann" / "index.html").write_text(angel_page(*sources("angel_phong_webgl1")))
    shutil.copytree(SUBMISSIONS / "angel_phong_webgl1", root / "ben")
    proc = cli("batch", str(root), "--assignment", "angel-phong", "--out", str(tmp_path / "out"), "--jobs", "1",
               "--no-images", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = {r["student"]: r for r in csv.DictReader(io.StringIO((tmp_path / "out" / "grades.csv").read_text()))}
    assert rows["ann"]["points"] == rows["ben"]["points"] == rows["ben"]["max_points"]


@pytest.mark.gl  # the CLI renders, in its own process
@pytest.mark.subprocess
def test_check_and_gradescope_take_a_page_as_they_take_files(tmp_path):
    """The student repository's `check` annotates the page's own line; Gradescope's results give
    the page's shaders full marks (issue 25, point 1: batch, Gradescope and check alike)."""
    from conftest import actions_env

    vs, fs = sources("angel_phong_webgl1")
    good = tmp_path / "upload"
    good.mkdir()
    (good / "index.html").write_text(angel_page(vs, fs))
    out = tmp_path / "results.json"
    proc = cli("grade", str(good), "--assignment", "angel-phong", "--format", "gradescope", "--output", str(out),
               cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-2000:]
    r = json.loads(out.read_text())
    scenes = [t for t in r["tests"] if t["max_score"] > 0]
    assert scenes and r["score"] == sum(t["max_score"] for t in scenes)

    repo = tmp_path / "repo"
    repo.mkdir()
    (repo / "shadergrade.yaml").write_text("assignment: angel-phong\n")
    page = angel_page(vs, fs.replace("fColor.a = 1.0;", "fColor.a = 1.0"))  # a semicolon missing
    (repo / "index.html").write_text(page)
    lines = page.splitlines()
    line = next(i for i, t in enumerate(lines, 1) if "fColor.a = 1.0" in t)
    after = next(i for i in range(line + 1, len(lines) + 1) if lines[i - 1].strip())  # where the parser stops
    proc = cli("check", cwd=repo, env=actions_env(tmp_path, repo))
    assert proc.returncode == 1
    errors = [x for x in proc.stdout.splitlines() if x.startswith("::error file=index.html,line=")]
    assert errors, proc.stdout[-2000:]
    assert int(errors[0].split("line=")[1].split(",")[0]) in (line, after)
