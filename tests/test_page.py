"""One submission's page (`grade --out`, `check --out`) in a real headless browser, and the
command line's consistency (one meaning per option, no abbreviations, options that need another)."""

from __future__ import annotations

import argparse
import json
import re

import pytest

from conftest import ROOT, browse, copy_submission, edited_phong, student_repo
from conftest import cli as run

# Load every image, and read the captions, the legend and the text; count the scripts but this
# probe and the images with event handlers.
LOOK = """
  loadImages(function (n, broken) { report({
    images: n, broken: broken,
    captions: Array.from(document.querySelectorAll("figcaption")).map(function (f) { return f.textContent; }),
    legend: (document.getElementById("legend") || {}).textContent || "",
    scripts: document.querySelectorAll("script:not(#probe-script)").length,
    imgs_with_handlers: document.querySelectorAll("img[onerror]").length,
    text: document.body.innerText}); });
"""


def test_grade_out_writes_one_page_that_shows_every_picture_labelled_with_its_legend(session, tmp_path, chromium):
    out = tmp_path / "out"
    proc = run("grade", str(ROOT / "student_template"), "--out", str(out), cwd=tmp_path)
    assert proc.returncode == 1 and f"open {out}/index.html" in proc.stdout
    seen = browse(chromium, out / "index.html", tmp_path, LOOK)
    # the template has no specular term: on each scene that costs points through the specular term
    # check, whose pictures (that term alone, the reference's, the difference) follow the scene's
    costly = [c for c in json.loads((out / "result.json").read_text())["cases"] if c["artifacts"].get("terms")]
    assert len(costly) == 8 and all(list(c["artifacts"]["terms"]) == ["specular"] for c in costly)
    assert seen["images"] == 3 * 8 + 3 * len(costly) and seen["broken"] == 0
    assert seen["captions"] == ["your render", "reference", "difference", "your specular term",
                                "reference specular term", "difference"] * 8
    for words in ("costs nothing", "costs points", "drawn by one render only", "NaN or Inf", "64/255"):
        assert words in seen["legend"]
    text = seen["text"]
    assert "48/80 points" in text and "specular term missing" in text
    assert "phong.frag:16" in text and "specularColor" in text  # a likely bug at its file and line
    assert "Specular term missing" in text  # what it looks like


def test_a_compile_error_is_on_the_page_at_its_line_and_student_text_stays_text(session, tmp_path, chromium):
    folder = copy_submission("compile_error_vec4_to_vec3", tmp_path / "s")
    vert = folder / "phong.vert"
    vert.write_text(vert.read_text().replace("void main()", "#error <script>alert(1)</script> <img src=x "
                                                            "onerror=alert(2)>\nvoid main()", 1))
    out = tmp_path / "out"
    run("grade", str(folder), "--out", str(out), cwd=tmp_path)
    seen = browse(chromium, out / "index.html", tmp_path, LOOK)
    assert seen["scripts"] == 0 and seen["imgs_with_handlers"] == 0 and seen["images"] == 0
    assert "phong.vert:" in seen["text"] and "<script>alert(1)</script>" in seen["text"]  # shown, as text


def test_check_out_shows_students_hidden_scenes_only_as_hidden_n_points(session, tmp_path, chromium):
    folder = edited_phong(tmp_path / "assignment", "02-sphere-offaxis-camera.yaml", "points: 10",
                          "points: 10\nhidden: true")
    repo = student_repo(tmp_path, "reflect_sign_flipped")
    out = tmp_path / "pictures"
    proc = run("check", "--assignment", str(folder), "--out", str(out), cwd=repo)  # pinned as a workflow would
    assert proc.returncode == 1 and (out / "index.html").is_file()
    seen = browse(chromium, out / "index.html", tmp_path, LOOK)
    assert "hidden: 10 points" in seen["text"] and "02-sphere" not in seen["text"]
    terms = sum(len(c["artifacts"].get("terms") or {}) for c in json.loads((out / "result.json").read_text())["cases"]
                if c["artifacts"])
    assert seen["images"] == 3 * 7 + 3 * terms and seen["broken"] == 0
    assert not list(out.glob("02-*"))


def test_a_misnamed_file_is_noted_on_every_channel(session, tmp_path):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    (folder / "phong.vert").rename(folder / "my_shader.vert")
    note = "used my_shader.vert as the vertex shader"
    out, gs = tmp_path / "out", tmp_path / "gs.json"
    table = run("grade", str(folder), "--out", str(out), cwd=tmp_path).stdout
    run("grade", str(folder), "--format", "gradescope", "--output", str(gs), cwd=tmp_path)
    env = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
           "GITHUB_OUTPUT": str(tmp_path / "o.txt"), "GITHUB_WORKSPACE": str(folder)}
    run("grade", str(folder), env=env, cwd=tmp_path)
    unescaped = re.sub(r"\\(.)", r"\1", json.loads(gs.read_text())["output"])
    for channel, text in (("terminal", table), ("page", (out / "index.html").read_text()),
                          ("gradescope", unescaped), ("summary", re.sub(r"\\(.)", r"\1",
                                                                       (tmp_path / "summary.md").read_text()))):
        assert note in text, channel


# -- the command line --------------------------------------------------------------------------------

def subcommands() -> dict[str, argparse.ArgumentParser]:
    from shadergrade.cli import _parser

    return subcommands_of(_parser())


def subcommands_of(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    def walk(parser: argparse.ArgumentParser, prefix: str = "") -> dict[str, argparse.ArgumentParser]:
        found = {prefix.strip(): parser}
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, child in action.choices.items():
                    found.update(walk(child, f"{prefix} {name}"))
        return found

    return walk(parser)


def test_every_option_has_help_no_abbreviations_and_one_meaning_per_name():
    for name, parser in subcommands().items():
        assert parser.allow_abbrev is False, name
        for action in parser._actions:
            if action.option_strings and action.help != argparse.SUPPRESS:
                assert action.help, (name, action.option_strings)
            if "-o" in action.option_strings:
                assert "--out" in action.option_strings, (name, "-o is --out, a folder, everywhere")
            if "--output" in action.option_strings:
                assert "-o" not in action.option_strings, name


def test_the_parser_built_for_one_command_reads_its_arguments_as_the_whole_parser_does(capsys):
    """main() builds only the options of the command it is given (cli._parser(only=...)): that
    command's help, every option's reading and every error are the whole parser's; the top level
    still lists every command."""
    from shadergrade.cli import _named_command, _parser

    whole = subcommands()
    commands = [name for name in whole if name and " " not in name]
    assert len(commands) == 11
    for name in commands:
        mine = {k: v for k, v in subcommands_of(_parser(only=name)).items() if k == name or k.startswith(name + " ")}
        for key, parser in mine.items():
            assert parser.format_help() == whole[key].format_help(), key
        assert _parser(only=name).format_help() == whole[""].format_help()
    samples = [["grade", "s", "--json", "-a", "gouraud-diffuse", "--junit", "j.xml"], ["check"],
               ["watch", "d", "-o", "o"], ["batch", "c", "--jobs", "2", "--no-images", "--lms", "canvas"],
               ["gradescope", "build", "--total", "visible"], ["classroom", "build", "--out", "o"],
               ["validate", "phong", "--mutants"], ["doctor", "--software"], ["grade", "s", "--jso"], ["grade"],
               ["nosuch"], ["batch", "c", "--lms", "webct"], ["--version"], []]
    for argv in samples:
        outcomes = []
        for parser in (_parser(), _parser(only=_named_command(argv))):
            try:
                outcomes.append(vars(parser.parse_args(argv)))
            except SystemExit as exc:
                outcomes.append(exc.code)
            outcomes.append(capsys.readouterr())
        assert outcomes[:2] == outcomes[2:], argv
    assert _named_command(["--version"]) is None and _named_command(["nosuch", "grade"]) == "nosuch"
    assert _named_command(["grade", "batch"]) == "grade"


@pytest.mark.parametrize("argv, says", [
    (["grade", "x", "--jso"], "unrecognized arguments: --jso"),  # not taken for --json
    (["check", "--outp", "x"], "unrecognized arguments: --outp"),
    (["grade", "x", "--output", "r.json"], "--output needs --format json or --format gradescope"),
    (["check", "--output", "r.json"], "--output needs --format json or --format gradescope"),
    (["grade", "x", "--json", "--format", "gradescope"], "--json and --format gradescope disagree"),
])
@pytest.mark.subprocess
def test_an_option_that_is_not_one_or_needs_another_is_an_error(tmp_path, argv, says):
    proc = run(*argv, cwd=tmp_path)
    assert proc.returncode == 2 and says in proc.stderr


def test_verbose_prints_no_empty_section():
    from shadergrade.report.terminal import render
    from shadergrade.results import BoundName, CaseResult, Diagnosis, GradeResult, Status

    diagnosed = CaseResult(id="a", title="", status=Status.PASS, points=10, max_points=10,
                           diagnosis=(Diagnosis("m", "M", "hint", 0.9, 0.99),))  # details: none but the mistake
    result = GradeResult(assignment="phong", submission="s", cases=(diagnosed,), errors=(), warnings=(),
                         bindings=(BoundName("vPosition", "vPosition", "vec4", False, False),), passing_score=0.8,
                         environment={})
    text = render(result, verbose=True)
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.endswith(":") and not line.startswith(" "):  # a section header
            assert i + 1 < len(lines) and lines[i + 1].startswith("  "), (line, text)
    assert "bound: canonical names only" in text
