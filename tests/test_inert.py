"""Student text is inert on every channel (issue 23, point 10); `#line` forgeries are in
tests/test_hardening.py, zip refusals in tests/test_intake.py.

The readers' rules, as the tests check them:
- the GitHub Actions runner reads a line of a step's output (split at LF, CR or CRLF) as a
  workflow command when, after its leading white space, it starts with `::`, or when it holds
  `##[` anywhere (actions/runner, src/Runner.Common/ActionCommand.cs, TryParseV2 and TryParse);
- the job summary is GitHub Flavored Markdown, a superset of CommonMark: a code span ends at the
  next run of as many backticks as opened it, and backslash escapes are literal inside it
  (CommonMark 0.31, 6.1 "Code spans"); markdown-it-py follows CommonMark and reads it here.
"""

from __future__ import annotations

import re
import shutil

import pytest
from markdown_it import MarkdownIt

from conftest import SUBMISSIONS, cli

pytestmark = pytest.mark.usefixtures("session")


def runner_reads_as_command(line: str) -> bool:
    return line.lstrip().startswith("::") or "##[" in line


def test_batch_on_actions_prints_students_names_as_text_never_as_commands(tmp_path):
    root = tmp_path / "class"
    names = ["::add-mask::secret", "##[error]boom", "::warning file=x::y", "  ::stop-commands::t"]
    for name in names:
        shutil.copytree(SUBMISSIONS / "compile_error_vec4_to_vec3", root / name)
    (root / "::error::not a submission.txt").write_text("x")
    out = tmp_path / "out"
    env = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp_path / "s.md"),
           "GITHUB_OUTPUT": str(tmp_path / "o.txt")}
    proc = cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", cwd=tmp_path, env=env)
    assert proc.returncode == 0, proc.stderr
    lines = (proc.stdout + proc.stderr).splitlines()
    assert lines and not [x for x in lines if runner_reads_as_command(x)]
    assert any("add-mask" in x for x in lines)  # said, as text
    rebuilt = cli("report", str(out / "results.jsonl"), "--out", str(tmp_path / "r"), cwd=tmp_path, env=env)
    assert not [x for x in (rebuilt.stdout + rebuilt.stderr).splitlines() if runner_reads_as_command(x)]


def test_a_backtick_in_a_file_name_keeps_the_job_summary_whole(tmp_path):
    repo = tmp_path / "repo"
    shutil.copytree(SUBMISSIONS / "compile_error_vec4_to_vec3", repo)
    name = "my`sha*der_|x.vert"
    (repo / "phong.vert").rename(repo / name)  # the file with the compile error
    (repo / "shadergrade.yaml").write_text("assignment: phong\n")
    env = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md"),
           "GITHUB_OUTPUT": str(tmp_path / "o.txt"), "GITHUB_WORKSPACE": str(repo)}
    cli("check", cwd=repo, env=env)
    summary = (tmp_path / "summary.md").read_text()
    html = MarkdownIt("commonmark").enable("table").render(summary)
    codes = re.findall(r"<code>(.*?)</code>", html)
    assert any(c.replace("&amp;", "&") == name.replace("&", "&amp;") for c in codes) or name in codes, codes
    # nothing of the student's name opened a code span or emphasis of its own
    assert "<em>" not in html and "<strong>sha" not in html
    table = html.split("<table>")[1].split("</table>")[0]
    assert all(row.count("<td>") == 5 for row in re.findall(r"<tr>.*?</tr>", table, re.S) if "<td>" in row)
