"""Names nothing sets, bound by what the render shows (issue 26, point 3): a course whose
framework left the names to each student grades without a new alias, says what it bound and
why, and no mistake passes by it."""

from __future__ import annotations

import re
import shutil

import pytest
from test_gaming import hostile

from conftest import SUBMISSIONS

INFERRED = "inferred from your render"


def test_a_courses_own_names_are_bound_from_the_render_and_told(grade):
    """The 2015 skeleton's `setUpPhong` was the students' to write: `Position`, `Color` and
    `reflectionCoefficient` (ka) are no names of the alias table, and read as 0 they left 3 % of
    the points; bound by the render, the hand-in is right."""
    result = grade("course2015_phong_students_own_names", "course2015-phong")
    assert result.errors == () and result.score == 1.0, [(c.id, c.match_fraction) for c in result.cases]
    bound = {b.name: b.role for b in result.bindings}
    assert (bound["Position"], bound["Color"], bound["reflectionCoefficient"]) == ("lightPosition", "lightColor", "ka")
    told = [w for w in result.warnings if INFERRED in w.message]
    assert len(told) == 3 and all(w.kind == "contract" and w.line for w in told)
    assert any("`Position`" in w.message and "lightPosition" in w.message for w in told)
    assert not [w for w in result.warnings if "is not one the harness sets" in w.message]


def test_a_mode_flag_nothing_sets_is_found_by_its_render(grade, tmp_path):
    """`uniform int shading;` with the lighting under `shading == 2`: the flag value that lights it."""
    folder = shutil.copytree(SUBMISSIONS / "correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    assert "gl_FragColor = " in text
    text = text.replace("void main()", "uniform int shading;\n\nvoid main()", 1)
    text = re.sub(r"gl_FragColor = ([^;]*);", r"gl_FragColor = shading == 2 ? \1 : vec4(1.0, 0.0, 1.0, 1.0);", text)
    frag.write_text(text)
    result = grade(folder)
    assert result.score == 1.0, [(c.id, c.match_fraction) for c in result.cases]
    [told] = [w.message for w in result.warnings if INFERRED in w.message]
    assert "`shading`" in told and "bound to 2" in told


# the catalogue's mistakes, written with names nothing sets: the same verdict as with the lecture's
RENAMED = {"lightColor": "Kolor", "ka": "coefA", "specularColor": "glint", "lightPosition": "lamp"}
MISTAKES = ("light-not-in-eye-space", "specular-without-light-colour", "light-colour-twice", "reflect-sign-flipped",
            "ambient-dropped", "diffuse-with-specular-colour")


@pytest.mark.parametrize("mistake", MISTAKES)
def test_a_mistake_written_with_unknown_names_keeps_its_verdict(mistake, grade, assignments, tmp_path):
    a = assignments["phong"]
    m = next(x for x in a.mistakes if x.id == mistake)
    defines = tuple((d, 1) for d in m.render.defines)
    known = hostile(tmp_path / "known", a, "", mistake_defines=defines)
    unknown = shutil.copytree(known, tmp_path / "unknown")
    for f in unknown.iterdir():
        text = f.read_text()
        for old, new in RENAMED.items():
            text = re.sub(rf"\b{old}\b", new, text)
        f.write_text(text)
    with_names, without = grade(known), grade(unknown)
    assert not with_names.passed
    # a name left unset may score a wrong term's render nearer than the wrong term (no highlight beats
    # a misplaced one), but never to a pass
    assert without.passed == with_names.passed, (mistake, with_names.score, without.score)


def test_a_name_no_role_fits_is_still_named_as_what_nothing_sets(grade, tmp_path):
    """A light colour declared as a mat2 fits no role: it stays 0 and is named, nothing inferred."""
    folder = shutil.copytree(SUBMISSIONS / "correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    text = text.replace("uniform vec4 lightColor;", "uniform mat2 lampColour;")
    text = re.sub(r"\blightColor\b", "vec4(lampColour[0], lampColour[1])", text)
    frag.write_text(text)
    result = grade(folder)
    assert not result.passed and not [w for w in result.warnings if INFERRED in w.message]
    assert any("`lampColour`" in w.message for w in result.warnings)


@pytest.mark.gl  # the CLI renders, in its own process
@pytest.mark.subprocess
def test_the_class_report_lists_the_names_bound_by_the_renders_for_the_assignments_aliases(tmp_path):
    import json
    from html.parser import HTMLParser

    from conftest import cli

    root = tmp_path / "class"
    shutil.copytree(SUBMISSIONS / "course2015_phong_students_own_names", root / "ann")
    shutil.copytree(SUBMISSIONS / "course2015_phong_students_own_names", root / "ben")
    shutil.copytree(SUBMISSIONS / "course2015_phong_correct", root / "cy")
    proc = cli("batch", str(root), "--assignment", "course2015-phong", "--out", str(tmp_path / "out"), "--jobs", "1",
               "--no-images", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = {json.loads(x)["student"]: json.loads(x)["result"] for x in
            (tmp_path / "out" / "results.jsonl").read_text().splitlines() if x.strip()}
    ann = {b["name"]: b for b in rows["ann"]["bindings"]}
    assert ann["Position"]["inferred"] is True and ann["Position"]["role"] == "lightPosition"
    assert all("inferred" not in b for b in rows["cy"]["bindings"])  # written only where true

    class Table(HTMLParser):  # the rows of <table id="inferred">, cell texts
        def __init__(self) -> None:
            super().__init__()
            self.inside, self.rows, self.cell = False, [], None

        def handle_starttag(self, tag, attrs):
            if tag == "table":
                self.inside = dict(attrs).get("id") == "inferred"
            elif self.inside and tag == "tr":
                self.rows.append([])
            elif self.inside and tag == "td":
                self.cell = ""

        def handle_endtag(self, tag):
            if tag == "table":
                self.inside = False
            elif self.inside and tag == "td" and self.cell is not None:
                self.rows[-1].append(self.cell.strip())
                self.cell = None

        def handle_data(self, data):
            if self.inside and self.cell is not None:
                self.cell += data

    page = Table()
    page.feed((tmp_path / "out" / "index.html").read_text())
    by_name = {r[0]: r for r in page.rows}
    assert by_name["Position"][1:3] == ["lightPosition", "2"] and "ann" in by_name["Position"][3]
    assert set(by_name) == {"Position", "Color", "reflectionCoefficient"}
