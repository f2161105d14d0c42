"""Compile and link errors are results located in the student's own file and line."""

from __future__ import annotations

from conftest import copy_submission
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
    assert result.errors and result.errors[0].kind == "link"
    assert "vNormal_eye" in result.errors[0].message
    assert result.cases[0].why is not None and result.cases[0].why.kind == "link"
