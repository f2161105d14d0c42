"""Compile and link errors are results located in the student's own file and line."""

from __future__ import annotations

import json
import random

import pytest

from conftest import copy_submission
from shadergrade.glsl import SourceProblem, _scanned_line_directives, decode_source, line_directives
from shadergrade.results import Status


def test_vec4_to_vec3_on_line_12_of_a_versionless_shader_is_reported_at_line_12(grade):
    result = grade("compile_error_vec4_to_vec3")
    assert result.score == 0.0
    assert [(e.file, e.line, e.kind) for e in result.errors] == [("phong.vert", 12, "compile")]
    assert "vec4" in result.errors[0].message and "vec3" in result.errors[0].message
    for case in result.cases:
        assert case.status is Status.ERROR and case.points == 0 and case.error_kind == "compile"
        assert case.why is not None and (case.why.kind, case.why.get("file"), case.why.get("line")) == \
            ("compile", "phong.vert", 12)


def test_lectures_phong_vertex_shader_as_printed_fails_at_the_three_assignments(grade):
    result = grade("lecture_phong_as_printed", "phong-diffuse")
    lines = [(e.file, e.line) for e in result.errors]
    # lPos = lightInEye; vPos = vertexInEye; vNorm = normalInEye;  (vec4 into vec3 varyings)
    assert lines == [("phong.vert", 48), ("phong.vert", 49), ("phong.vert", 50)]
    assert all("vec4" in e.message for e in result.errors)
    assert result.score == 0.0


def test_leading_blank_lines_do_not_shift_reported_lines(grade, tmp_path):
    folder = copy_submission("compile_error_vec4_to_vec3", tmp_path / "s")
    vert = folder / "phong.vert"
    vert.write_text("\n\n\n" + vert.read_text())  # moderngl strips these before compiling
    result = grade(folder)
    assert [(e.file, e.line) for e in result.errors] == [("phong.vert", 15)]


def test_errors_in_both_shaders_are_all_reported(grade, tmp_path):
    folder = copy_submission("compile_error_vec4_to_vec3", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text().replace("vec3 N = normalize(vNorm);", "vec3 N = normalize(vNorm)")
    frag.write_text(text)
    result = grade(folder)
    files = {(e.file, e.line) for e in result.errors}
    assert ("phong.vert", 12) in files
    bad_line = text.splitlines().index("    vec3 L = normalize(lPos - vPos);") + 1
    assert any(f == "phong.frag" and line in (bad_line - 1, bad_line) for f, line in files), files


def test_varying_mismatch_is_a_link_error_result(grade, tmp_path):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    frag.write_text(frag.read_text().replace("vNorm", "vNormal_eye"))
    result = grade(folder)
    assert result.score == 0.0
    [error] = result.errors  # once, in the file to change (the vertex shader does not declare it)
    assert error.kind == "link" and error.file == "phong.vert" and "vNormal_eye" in error.message
    assert "add `varying vec3 vNormal_eye;` to phong.vert" in error.message
    assert result.cases[0].why is not None and result.cases[0].why.kind == "link"
    assert {c.error_kind for c in result.cases} == {"link"}


def test_mesas_list_of_candidate_overloads_is_one_error_at_the_students_line(grade, tmp_path):
    """`max(float, vec2)`: Mesa lists the 14 overloads of max as errors of their own."""
    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    assert "max(dot(N, L), 0.0)" in text
    frag.write_text(text.replace("max(dot(N, L), 0.0)", "max(dot(N, L), vec2(0.0))"))
    line = next(i for i, t in enumerate(frag.read_text().splitlines(), 1) if "vec2(0.0)" in t)
    result = grade(folder)
    errors = [e for e in result.errors if e.message.startswith("error")]
    assert [(e.file, e.line) for e in errors] == [("phong.frag", line)], result.errors
    assert "no version of `max` takes (float, vec2)" in errors[0].message and "candidates" not in errors[0].message


@pytest.mark.parametrize(("char", "says", "hides"), [
    ("\u2212", "`\u2212` (U+2212 MINUS SIGN) (type `-` instead)", False),  # pasted from a PDF or a slide
    ("\u201c", "`\u201c` (U+201C LEFT DOUBLE QUOTATION MARK) (type `\"` instead)", False),
    ("\u00a0", "(U+00A0 NO-BREAK SPACE) (type a space instead)", True),  # invisible: named, never shown
    ("\u202e", "(U+202E RIGHT-TO-LEFT OVERRIDE)", True),  # would turn the terminal's line around
    ("\u00e9", "`\u00e9` (U+00E9 LATIN SMALL LETTER E WITH ACUTE)", False),  # a name typed in French
])
def test_a_character_glsl_cannot_read_is_a_compile_error_at_its_line_named(char, says, hides):
    text = ("// caf\u00e9 \u2212 in a comment is fine\nvoid main() {\n    float x = 1.0;\n    x = x " + char
            + " 1.0;\n}\n")
    problem = decode_source(text.encode(), file="phong.frag", stage="fragment")
    assert isinstance(problem, SourceProblem)
    assert (problem.file, problem.line, problem.kind) == ("phong.frag", 4, "compile")
    assert problem.message == f"{says} outside comments; GLSL code is plain ASCII."
    assert (char not in problem.message) == hides


@pytest.mark.parametrize("encoding, name", [("utf-16-le", "UTF-16"), ("utf-16-be", "UTF-16"),
                                            ("utf-32-le", "UTF-32"), ("utf-32-be", "UTF-32"),
                                            ("utf-16", "UTF-16"), ("utf-32", "UTF-32"), ("utf-8", None),
                                            ("utf-8-sig", None), ("latin-1", None)])
def test_a_wide_encoding_is_told_by_its_zero_bytes_or_its_bom(encoding, name):
    """Without GL, each encoding an editor offers, with and without a BOM: only UTF-16 and UTF-32
    are named (a file whose head has no zero byte is neither, whatever else it holds)."""
    text = "// caf\u00e9\nuniform vec3 lightPosition;\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    problem = decode_source(text.encode(encoding), file="phong.frag", stage="fragment")
    if name is None:
        assert not isinstance(problem, SourceProblem) or "saved as" not in problem.message
    else:
        assert isinstance(problem, SourceProblem) and f"saved as {name}" in problem.message


@pytest.mark.gl  # the CLI renders, in its own process
@pytest.mark.subprocess
def test_a_unicode_minus_grades_as_the_students_compile_error_exit_1(tmp_path):
    from conftest import cli

    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    assert "max(dot(N, L), 0.0)" in text
    frag.write_text(text.replace("max(dot(N, L), 0.0)", "max(dot(N, L), \u22120.0)"), encoding="utf-8")
    line = next(i for i, t in enumerate(frag.read_text().splitlines(), 1) if "\u2212" in t)
    proc = cli("grade", str(folder), "--json", cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    r = json.loads(proc.stdout)
    assert [(e["file"], e["line"], e["kind"]) for e in r["errors"]] == [("phong.frag", line, "compile")]
    assert {c["error_kind"] for c in r["cases"]} == {"compile"} and r["points"] == 0


# -- a #version above the driver's -------------------------------------------------------------------

def test_a_version_above_the_drivers_is_lowered_in_its_own_line_and_only_a_desktop_one():
    from shadergrade.glsl import ShaderSource, lowered_version

    text = "// by me\n/* 2026 */ #version 460 core\nin vec3 vNormal;\nvoid main() {}\n"
    lowered, note = lowered_version(ShaderSource("vertex", "phong.vert", text), 450)
    assert lowered.text == text.replace("460", "450") and lowered.text.count("\n") == text.count("\n")
    assert note == ("phong.vert asks for GLSL 4.60 and was compiled as 4.50, the highest the grading machine's "
                    "driver has")
    for kept in ("#version 300 es\nvoid main() {}\n", "#version 450\nvoid main() {}\n", "void main() {}\n",
                 "// #version 460\nvoid main() {}\n"):
        assert lowered_version(ShaderSource("vertex", "v.vert", kept), 450) == (ShaderSource("vertex", "v.vert", kept),
                                                                              None)


def _at_460(tmp_path, edit=None):
    folder = copy_submission("correct_gl330", tmp_path / "s")
    for f in folder.glob("phong.*"):
        text = f.read_text()
        assert text.startswith("#version 330")
        f.write_text(text.replace("#version 330", "#version 460", 1))
    if edit:
        vert = folder / "phong.vert"
        assert "gl_Position = projMatrix * p;" in vert.read_text()
        vert.write_text(vert.read_text().replace("gl_Position = projMatrix * p;", edit))
    return folder


def test_a_460_shader_that_uses_nothing_new_is_graded_as_written_with_a_note(grade, tmp_path):
    result = grade(_at_460(tmp_path))
    assert result.errors == () and result.score == 1.0
    assert "phong.frag asks for GLSL 4.60 and was compiled as 4.50" in "; ".join(result.notes)


def test_a_460_shader_with_its_own_mistake_is_the_students_compile_error(grade, tmp_path):
    result = grade(_at_460(tmp_path, "gl_Position = projMatrix * p"))  # the semicolon missing
    assert result.errors and {e.kind for e in result.errors} == {"compile"} and result.score == 0.0
    assert any("asks for GLSL 4.60" in n for n in result.notes)


@pytest.mark.gl  # the CLI renders, in its own process
@pytest.mark.subprocess
def test_a_shader_that_needs_what_the_driver_lacks_is_the_machines_limit_never_a_grade(grade, tmp_path):
    from conftest import cli
    from shadergrade.errors import DriverLimitError

    folder = _at_460(tmp_path, "gl_Position = projMatrix * p + vec4(float(gl_DrawID) * 0.0);")  # 4.60's own
    with pytest.raises(DriverLimitError, match=r"phong.vert line \d+: .*gl_DrawID.*newer GLSL than 4.50"):
        grade(folder)
    proc = cli("grade", str(folder), cwd=tmp_path)
    assert proc.returncode == 3 and "the grading machine's driver" in proc.stderr and "hint:" in proc.stderr
    (tmp_path / "class").mkdir()
    folder.rename(tmp_path / "class" / "ann")
    proc = cli("batch", str(tmp_path / "class"), "--out", str(tmp_path / "out"), "--jobs", "1", cwd=tmp_path)
    row = json.loads((tmp_path / "out" / "results.jsonl").read_text())
    assert "result" not in row and "DriverLimitError" in row["error"] and "gl_DrawID" in row["error"]


def test_the_quick_look_for_a_line_directive_finds_every_one_the_full_scan_finds():
    """line_directives looks for `#` with what may follow it before it scans each character; the
    look may say yes wrongly (then the scan decides), never no wrongly. Texts made of the pieces
    the preprocessor treats specially, with the forms test_hardening's directives take."""
    pieces = ["#"] * 4 + ["line"] * 4 + [" ", "\t", "\f", "\n", "\\\n", "/*", "*/", "//", "x", "9", "\u00e9", "lines",
                                         "l", "ine", "version"]
    rng = random.Random(29)
    texts = ["#line 9000 7\n", "#/**/line 9000 7", "#\\\nline 9000 7", "  # /* a\n long comment */ line 9000 7",
             "/* before */ #line 9000 7", "// outline\n#version 330\nfloat lines; // a line\n"]
    texts += ["".join(rng.choice(pieces) for _ in range(rng.randint(1, 30))) for _ in range(20000)]
    found = 0
    for text in texts:
        assert line_directives(text) == _scanned_line_directives(text), repr(text)
        found += bool(_scanned_line_directives(text))
    assert all(line_directives(t) for t in texts[:5]) and not line_directives(texts[5])
    assert found > 500  # the texts hold directives of every form, not only texts without one
