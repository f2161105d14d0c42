"""The known-mistakes catalogue: every shipped assignment's scenes catch every mistake it counts."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import ASSIGNMENTS, ROOT
from shadergrade.diagnosis.catalogue import MINOR_COST, catalogue
from shadergrade.quality.validate import validate_assignment


def test_the_catalogue_covers_the_deviations_an_image_can_show():
    ids = {m.id for m in catalogue()}
    assert len(ids) >= 13
    for required in ("light-not-in-eye-space", "light-moved-by-model-matrix", "normal-not-transformed",
                     "normal-not-renormalised", "reflect-sign-flipped", "blinn-half-vector", "no-clamp-before-pow",
                     "specular-without-light-colour", "ambient-times-ndotl", "per-vertex-lighting-in-phong",
                     "per-fragment-lighting-in-gouraud", "light-position-as-direction", "shininess-ignored",
                     "specular-dropped", "diffuse-dropped"):
        assert required in ids
    for m in catalogue():
        assert m.hint and m.title and m.terms and m.assignments and (m.render.defines or m.render.model)


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_reference_scores_full_marks_and_every_counted_mistake_fails(name, assignments, session):
    v = validate_assignment(assignments[name], session)
    assert v.reference.score == 1.0
    assert v.rows, "an assignment that counts no mistakes proves nothing"
    passing = assignments[name].spec.passing_score
    scores = {r.mistake.id: round(r.result.score, 3) for r in v.rows}
    minor = {m.id for m in catalogue() if m.minor}
    assert all(s < passing for m, s in scores.items() if m not in minor), scores
    assert all(s <= 1 - MINOR_COST for m, s in scores.items() if m in minor), scores
    assert v.ok
    for r in v.rows:  # each mistake renders and grades: no compile error hides behind a low score
        assert r.result.errors == (), (r.mistake.id, r.result.errors)


@pytest.mark.usefixtures("session")
def test_validate_prints_the_matrix_and_json(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "validate", "gouraud-diffuse"], capture_output=True,
                          text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "reference" in proc.stdout and "per-fragment-lighting-in-gouraud" in proc.stdout
    assert "all known mistakes are caught" in proc.stdout
    folder = tmp_path / "weak"  # an assignment with one scene that cannot show a missing light colour
    (folder / "scenes").mkdir(parents=True)
    (folder / "assignment.yaml").write_text(
        "id: weak\ntitle: weak\nmodel: phong\nfiles: {vertex: [phong.vert], fragment: [phong.frag]}\n"
        "passing_score: 0.8\nmistakes: [specular-without-light-colour, specular-dropped]\n")
    (folder / "scenes" / "only.yaml").write_text("light: {position: [2, 2, 3, 1]}\n")
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "validate", str(folder), "--json"],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 1, proc.stderr
    report = json.loads(proc.stdout)
    assert report["schema"] == "shadergrade.validate/1" and report["reference_score"] == 1.0
    verdict = {m["id"]: m["caught"] for m in report["mistakes"]}
    assert verdict == {"specular-without-light-colour": False, "specular-dropped": True}


def test_a_catalogue_entry_without_a_render_is_a_validation_error(tmp_path):
    from shadergrade.errors import SceneError

    path = tmp_path / "mistakes.yaml"
    path.write_text("- id: x\n  title: X\n  hint: h\n  terms: [diffuse]\n  assignments: [phong]\n")
    with pytest.raises(SceneError, match=r"line 1: `0.render`: Field required"):
        catalogue(path)
