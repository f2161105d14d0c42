"""Mutation analysis: mutants of the reference made automatically, graded on an assignment's
scenes and probed on variations of them (validate.py, mutate.py, probes.py)."""

from __future__ import annotations

import json
import re
from collections import Counter
from dataclasses import replace

import numpy as np
import pytest

from conftest import cli
from shadergrade.assignment import ONE_LIGHT_COLOUR
from shadergrade.glsl import ShaderSource
from shadergrade.quality import mutate, probes
from shadergrade.quality.validate import KILL_TARGET, analyse_mutants
from shadergrade.reference import Model, Variant, reference_sources

DEFAULT = Variant(True, False, "inverse_transpose")


def _phong() -> tuple[ShaderSource, ShaderSource]:
    return reference_sources(Model("phong"), DEFAULT)


def test_flattening_keeps_the_code_the_driver_compiles_and_nothing_else():
    vs, fs = _phong()
    flat = mutate.flatten(fs.text)
    assert "#if" not in flat and "MISTAKE" not in flat and "//" not in flat
    assert flat.startswith("#version 120\n")
    assert "NdotL = max(NdotL, 0.0);" in flat  # CLAMP_DIFFUSE 1
    assert "if (dot(N, L) <= 0.0)" not in flat  # GATE_SPECULAR 0
    gated = reference_sources(Model("phong"), Variant(False, True, "inverse_transpose"))[1]
    assert "NdotL = max(NdotL, 0.0);" not in mutate.flatten(gated.text)
    assert "if (dot(N, L) <= 0.0) specular = vec3(0.0);" in mutate.flatten(gated.text)
    assert "normalMatrix * vNormal" in mutate.flatten(vs.text)


def test_every_operator_makes_the_mutants_it_describes():
    vs, fs = _phong()
    found = mutate.mutants(vs, fs, reference_sources(Model("gouraud"), DEFAULT))
    by = {(m.kind, m.before, m.after): m for m in found}
    assert set(mutate.KINDS) == {m.kind for m in found}
    assert len({m.id for m in found}) == len(found)
    assert len({(m.vertex.text, m.fragment.text) for m in found}) == len(found)  # all distinct
    expected = [
        ("input", "specularColor", "vec4(1.0)"),  # a hard-coded white highlight
        ("input", "shininess", "32.0"),
        ("input", "lightPosition", "vec4(0.0, 0.0, 1.0, 0.0)"),
        ("input", "diffuseColor", "ambientColor"),  # another uniform of the same type
        ("input", "vNorm", "vPos"),  # another varying
        ("operand", "ks * specularColor.rgb * pow(RdotV, n)", "ks * specularColor.rgb"),
        ("operand", "ambient + fatt * (light * diffuse + lightSpec * specular)", "ambient"),
        ("operator", "lightInEye - pointInEye", "lightInEye + pointInEye"),
        ("call", "normalize(normalInEye)", "(normalInEye)"),
        ("call", "max(dot(R, V), 0.0)", "(dot(R, V))"),
        ("call", "reflect(-L, N)", "reflect(N, -L)"),
        ("sign", "-L", "L"),
        ("sign", "lightInEye - pointInEye", "(pointInEye - lightInEye)"),
        ("w1", "normalize(eye - pointInEye)", "normalize(vec4(eye - pointInEye, 1.0)).xyz"),
        ("swizzle", "specularColor.rgb", "specularColor.bgr"),
        ("literal", "0.0", "1.0"),
    ]
    for key in expected:
        assert key in by, key
    m = by[("input", "specularColor", "vec4(1.0)")]
    assert m.stage == "fragment" and "specularColor" not in m.fragment.text.split("void main")[0].split(
        "vec3 illuminate")[1]
    assert m.vertex.text == mutate.flatten(vs.text)  # one stage changed
    stage = next(m for m in found if m.kind == "stage")
    assert "varying vec4 color" in stage.vertex.text


def test_probes_vary_what_the_scenes_vary_and_hold_the_rest(assignments):
    a = assignments["phong"]
    scenes = a.scenes
    assert tuple(a.spec.fixed) == ("light.attenuation",)
    # the lecture's light has one colour: no scene sets light.specular, which is held with its reason
    assert probes.constant(scenes) == ("light.specular", "light.attenuation")
    assert a.held == {"light.attenuation": a.spec.fixed["light.attenuation"], "light.specular": ONE_LIGHT_COLOUR}
    made = probes.probes("phong", scenes, tuple(a.held))
    assert made == probes.probes("phong", scenes, tuple(a.held))  # seeded: the same every run
    free = [p for p in made if p.held_group is None]
    assert len(free) == probes.FREE_PER_SCENE * len(scenes)
    for p in free:
        assert p.scene.light.attenuation == p.base.light.attenuation
        assert p.scene.material.specular != p.base.material.specular
    held_probes = [p for p in made if p.held_group is not None]
    assert [p.held_group for p in held_probes] == ["specular light", "attenuation"]
    assert held_probes[1].scene.light.attenuation != (1.0, 0.0, 0.0)
    assert held_probes[1].scene.material == held_probes[1].base.material
    assert held_probes[0].scene.light.specular is not None and free[0].scene.light.specular is None
    one = free[0].one("material.shininess")
    assert one.material.shininess == dict(free[0].changes)["material.shininess"]
    assert replace(one, material=free[0].base.material, id=free[0].base.id) == free[0].base
    # what no scene varies but nothing fixes is varied all the same: a white highlight everywhere is a gap
    white = tuple(replace(s, material=replace(s.material, specular=(1.0, 1.0, 1.0, 1.0))) for s in scenes)
    assert "material.specular" in probes.constant(white)
    assert all(p.scene.material.specular != (1.0, 1.0, 1.0, 1.0)
               for p in probes.probes("white", white, ("light.attenuation",)) if p.held_group is None)
    # the 2013 skeleton fixes its matrices: probes turn them only in the held probes
    fw = assignments["course2013-phong"]
    assert {"model", "view", "light.ambient", "material.ka"} <= set(fw.spec.fixed)
    for p in probes.probes("course2013-phong", fw.scenes, tuple(fw.spec.fixed)):
        same = np.allclose(p.scene.matrices_rowmajor()[1], p.base.matrices_rowmajor()[1])
        assert same == (p.held_group != "camera")


def test_a_flattened_reference_renders_the_same_pixels(session, assignments, grade):
    from shadergrade.grading.worker import grade_inline
    from shadergrade.quality.validate import _as_submission

    a = assignments["phong"]
    vs, fs = _phong()
    flat = (replace(vs, text=mutate.flatten(vs.text)), replace(fs, text=mutate.flatten(fs.text)))
    result, _ = grade_inline(a, _as_submission("flat", flat), session=session)
    assert result.score == 1.0 and all(c.match_fraction == 1.0 for c in result.cases)


def test_an_assignment_kills_its_mutants_and_names_the_blind_spots_of_its_framework(session, assignments):
    seen: list[tuple[int, int]] = []
    analysis = analyse_mutants(assignments["course2013-gouraud-diffuse"], session,
                               progress=lambda done, total: seen.append((done, total)))
    assert seen == [(i, len(analysis.rows)) for i in range(len(analysis.rows))]  # each mutant, as it starts
    counts = Counter(r.outcome for r in analysis.rows)
    assert counts["killed"] >= 50 and counts["survived"] == 0 and analysis.ok
    assert sum(counts.values()) == len(analysis.rows)
    # what the skeleton fixes (its matrices, no ambient, kd = 1, no attenuation) hides mutants:
    # blind spots, named by the held group; an unused reflect() is equivalent
    blind = Counter(r.fix for r in analysis.of("blind"))
    assert {"camera", "model transform", "attenuation", "diffuse"} <= set(blind)
    assert any(r.mutant.before == "reflect(-L, N)" for r in analysis.of("equivalent"))
    assert all(r.score is not None and r.score >= 0.8 for r in analysis.of("blind"))


def test_the_lecture_scenes_kill_a_hard_coded_white_highlight_and_every_ignored_input(session, assignments):
    """The issue's example: a white specular colour used to pass `phong` with 83 %."""
    analysis = analyse_mutants(assignments["phong"], session,  # each input replaced by a constant
                               only=lambda m: m.kind == "input" and (m.after[0].isdigit()
                                                                     or m.after.startswith(("vec", "mat"))))
    rows = {(r.mutant.before, r.mutant.after): r for r in analysis.rows}
    assert rows[("specularColor", "vec4(1.0)")].outcome == "killed"
    constants = [r for r in analysis.rows if r.mutant.kind == "input"]
    assert len(constants) >= 15
    for r in constants:  # every input replaced by a constant: caught, but attenuation (no scene uses it)
        assert r.outcome == ("blind" if r.mutant.before == "attenuation" else "killed"), r.mutant.description


def test_a_survivor_comes_with_the_scene_change_that_shows_it(session, assignments, tmp_path):
    """Scenes with a white highlight only: the white specular mutant passes, and the suggestion
    is a coloured specular material."""
    from shadergrade.assignment import load_assignment

    folder = tmp_path / "white"
    (folder / "scenes").mkdir(parents=True)
    src = assignments["phong"].folder
    (folder / "assignment.yaml").write_text((src / "assignment.yaml").read_text().replace("id: phong", "id: white"))
    for f in sorted((src / "scenes").glob("*.yaml"))[:4]:
        text = f.read_text()

        text = re.sub(r"specular: \[[^\]]*\]", "specular: [1, 1, 1, 1]", text)
        (folder / "scenes" / f.name).write_text(text)
    a = load_assignment(folder)
    analysis = analyse_mutants(a, session, only=lambda m: (m.before, m.after) == ("specularColor", "vec4(1.0)"))
    (row,) = analysis.rows
    assert row.outcome == "survived" and row.score == 1.0
    assert "material.specular" in row.fix and "it scores" in row.fix and not analysis.ok


@pytest.mark.gl  # the CLI's validate renders, in its own process
@pytest.mark.subprocess
def test_validate_mutants_prints_the_table_and_the_json(tmp_path):
    p = cli("validate", "course2013-gouraud-diffuse", "--mutants", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "killed 61 of 61 that the scenes could show (100.0 %" in p.stdout
    assert "blind spots (only what the assignment fixes would show them):" in p.stdout
    assert "camera: 3 mutants; fixed because the skeleton hard-codes its view matrix, the identity" in p.stdout
    j = cli("validate", "course2013-gouraud-diffuse", "--mutants", "--json", cwd=tmp_path)
    data = json.loads(j.stdout)["mutants"]
    assert set(data) >= {"generated", "equivalent", "killed", "survived", "blind", "stillborn", "kill_rate"}
    assert data["generated"] == data["equivalent"] + data["killed"] + len(data["survived"]) + data["blind"] \
        + data["stillborn"]
    assert data["kill_rate"] >= KILL_TARGET and data["survived"] == []


def test_validate_mutants_shows_its_progress_every_tenth_on_a_log(capsys):
    """`validate --mutants` said nothing for a minute: a line every 10 % where stderr is no terminal."""
    from shadergrade.cli import _mutant_progress

    show = _mutant_progress()
    for i in range(40):
        show(i, 40)
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 10 and lines[0].startswith("mutants: 0/40 graded in")
    assert lines[-1].startswith("mutants: 36/40")
