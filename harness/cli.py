"""The command line: one subcommand, one keyword-only function.

Exit codes: 0 passed; 1 graded but below the passing score; 2 bad input (unreadable submission,
invalid scene); 3 environment error (no GL); 4 a bug of ours. Documented in README.md.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from .errors import MACHINE_ERRNOS, HarnessError, OutputError
from .resources import DEFAULT_ASSIGNMENT, shipped_assignments

if TYPE_CHECKING:
    from .grading.worker import Images
    from .report.visibility import Visibility
    from .results import GradeResult
    from .scene import FilesSpec

EXIT_PASSED, EXIT_BELOW, EXIT_INPUT, EXIT_ENV, EXIT_INTERNAL = 0, 1, 2, 3, 4


FORMATS = ("table", "json", "gradescope")


def grade(*, submission: Path, assignment: str | None = None, json_out: bool = False, fmt: str | None = None,
          output: Path | None = None, junit: Path | None = None, out: Path | None = None, student: bool = False,
          software: bool = False, isolate: bool = True, verbose: bool = False,
          gradescope_hidden: str = "after_due_date", gradescope_total: str | None = None) -> int:
    """Grade one submission folder and report it: table, JSON or Gradescope, JUnit, PNGs in `out`."""
    if _exits_after:
        # The process ends with this grade. Python's cyclic collections in it (about 100, 20-30 ms
        # of a half-second grade) look at the modules it imports, all alive: nothing a grade makes
        # lives in cycles for long, and one grade's garbage is small. The render server forked
        # below inherits it, for its one grade. `watch` and a batch's workers keep collecting.
        import gc

        gc.disable()
    # Fork the render server first, before numpy: the child imports numpy and the GL module while
    # this process imports and parses the assignment, instead of after (a 2-core machine runs both).
    from .grading.worker import Worker, grade_inline

    for folder in (out, output and output.parent, junit and junit.parent):
        if folder is not None:
            folder.mkdir(parents=True, exist_ok=True)  # a path that cannot be written fails now, not after grading
    worker = Worker(software=software).start() if isolate else None
    try:
        from .assignment import load_assignment
        from .submission import load_submission

        shown = None
        if fmt == "gradescope":  # a wrong setting fails before anything is graded
            from .report.visibility import Visibility

            shown = Visibility(gradescope_hidden, gradescope_total)

        def compile_early(files: FilesSpec) -> None:
            """The student's program to the render server while the rest of the assignment is
            validated (a first run's, or an edited one's): Worker.grade takes its answer."""
            try:
                early = load_submission(submission, files)
            except Exception:  # the submission's own load below says what is wrong with it
                return
            if worker is not None and early.complete and not early.problems:
                assert early.vertex and early.fragment
                worker.gl.compile_ahead(early.vertex, early.fragment)

        spec = load_assignment(assignment, files_known=compile_early if worker is not None else None)
        sub = load_submission(submission, spec.spec.files)
        pictures = out is not None or fmt == "gradescope"  # Gradescope's tests show them inline
        if worker is not None:
            result, images = worker.grade(spec, sub, images=pictures)
        else:
            result, images = grade_inline(spec, sub, software=software, images=pictures)
    finally:
        if worker is not None:
            worker.close(wait=not _exits_after)
    return _report(result, images, folder=submission, fmt=fmt or ("json" if json_out else "table"), output=output,
                   junit=junit, out=out, student=student, verbose=verbose, shown=shown)


_classroom_written = False  # check on Actions: the Classroom results are out, and stand whatever fails after


def _report(result: GradeResult, images: Images, *, folder: Path, fmt: str, output: Path | None,
            junit: Path | None, out: Path | None, student: bool, verbose: bool, shown: Visibility | None = None) -> int:
    """Every output asked for, each written whatever became of the others (a full disk stops one,
    not the grade's other readers); then, if one could not be written, a MachineError (exit 3):
    the grade is not lost, but it has not reached all its readers."""
    global _classroom_written
    from .report import json_report, terminal
    from .report.redact import for_students

    failed: list[str] = []

    def writing(what: str, write: Callable[[], object]) -> None:
        try:
            write()
        except OSError as exc:
            failed.append(f"{what} ({exc.strerror or exc})")

    full, all_images = result, images  # Gradescope's results.json hides the hidden scenes itself
    if student:  # hidden scenes: "hidden: N points" together, no images, reference or hints
        result = for_students(result)
        images = {k: v for k, v in images.items() if any(c.id == k for c in result.cases)}
    on_actions = os.environ.get("GITHUB_ACTIONS") == "true"
    if on_actions:  # the grade's way to Classroom first
        from .report import github

        lines, not_written = github.write_actions_outputs(result, folder=folder)
        failed += not_written
        _classroom_written = not any(f.startswith("$GITHUB_OUTPUT") for f in not_written)
        for line in lines:
            sys.stdout.write(line + "\n")
    if out is not None:
        from .report import page
        from .report.artifacts import write_artifacts

        try:
            result = write_artifacts(result, images, out)
            (out / "result.json").write_text(json_report.dumps(result) + "\n", encoding="utf-8")
            page.write(result, out)
        except OSError as exc:
            failed.append(f"{out}/ ({exc.strerror or exc})")
    if junit is not None:
        from .report import junit as junit_report

        writing(str(junit), lambda: junit_report.write(result, junit))
    if fmt == "gradescope":
        from .report import gradescope
        from .report.visibility import DEFAULT

        target = output or Path("results.json")
        writing(str(target), lambda: gradescope.write(full, target, all_images, shown or DEFAULT))
    if fmt == "json":
        text = json_report.dumps(result) + "\n"
        if output is not None:
            writing(str(output), lambda: output.write_text(text, encoding="utf-8"))
        else:
            sys.stdout.write(text)
    if fmt in ("table", "gradescope"):  # results.json goes to a file; the person running it reads the table
        terminal.print_result(result, verbose=verbose, inert=on_actions)
        if out is not None:
            sys.stdout.write(f"the page, its images and result.json written to {out}/ (open {out}/index.html)\n")
    if failed:
        from .errors import MachineError

        raise MachineError(f"graded ({result.points:g}/{result.max_points:g} points), but could not write "
                           + ", ".join(failed),
                           hint="free some space (or fix the paths) and run it again: the grade is the same")
    if any(e.kind == "input" for e in result.errors):
        return EXIT_INPUT
    return EXIT_PASSED if result.passed else EXIT_BELOW


PIN_VARIABLE = "SHADERGRADE_ASSIGNMENT"  # what a course's workflow sets to pin the assignment `check` grades


def check(*, folder: Path = Path("."), assignment: str | None = None, junit: Path | None = None,
          fmt: str | None = None, output: Path | None = None, out: Path | None = None, software: bool = False,
          verbose: bool = False) -> int:
    """The student repository's check, student view: the assignment the course's workflow pins
    (--assignment, or SHADERGRADE_ASSIGNMENT), else the shipped one its shadergrade.yaml names."""
    global _classroom_written
    _classroom_written = False  # this check's own: set when its results reach Classroom
    return grade(submission=folder, assignment=checked_assignment(folder, assignment), fmt=fmt, output=output,
                 junit=junit, out=out, student=True, software=software, verbose=verbose)


def checked_assignment(folder: Path, pinned: str | None = None) -> str:
    """The assignment `check` grades `folder` against. Only what the student cannot change chooses
    it: a pin (the flag or the variable, set by the course's workflow) naming a shipped assignment
    or a folder outside the repository, or else a shipped name in the repository's
    shadergrade.yaml. A folder the student could have written (anything inside the repository, or
    a path in shadergrade.yaml) would let them grade themselves on scenes of their own."""
    from .assignment import looks_like_path, resolve
    from .errors import InputError

    pinned = pinned or os.environ.get(PIN_VARIABLE) or None
    if pinned is not None:
        if not looks_like_path(pinned):
            return pinned
        path = resolve(pinned).parent.resolve()
        for repo in {folder.resolve(), *(Path(w).resolve() for w in (os.environ.get("GITHUB_WORKSPACE"),) if w)}:
            if path == repo or repo in path.parents:
                raise InputError(f"the pinned assignment {pinned} lies inside the repository being graded ({repo}), "
                                 "where the student can change it",
                                 hint="check out the course's assignment folder outside the repository (e.g. under "
                                      "$RUNNER_TEMP) and pin that path, or pin a shipped assignment's name")
        return str(path)
    config = folder / "shadergrade.yaml"
    if not config.is_file():
        raise InputError(f"{config}: not found", hint="a repository made from the student template has one; it "
                                                      "names the assignment, e.g. `assignment: phong`")
    from .yamlfile import read_yaml  # bounded: no alias bomb, no duplicate keys

    data, _ = read_yaml(config)
    name = data.get("assignment") if isinstance(data, dict) else None
    if not isinstance(name, str):
        raise InputError(f"{config}: `assignment`: give the name of a shipped assignment (phong, gouraud, ...)")
    if looks_like_path(name):
        raise InputError(f"{config}: `assignment: {name}` is a folder; shadergrade.yaml may only name a shipped "
                         "assignment (phong, gouraud, ...)",
                         hint=f"a course with its own scenes pins them in its workflow: {PIN_VARIABLE}=PATH or "
                              "`shadergrade check --assignment PATH`, with the folder outside the repository "
                              "(docs/ci.md)")
    return name


def _check_failed(folder: Path, message: str, pinned: str | None = None) -> None:
    """On GitHub Actions a check that cannot grade still leaves the Classroom a result (0 points,
    of the assignment's if it can be read), a summary and an annotation: never nothing."""
    if os.environ.get("GITHUB_ACTIONS") != "true":
        return
    from .report import github

    if _classroom_written:  # the grade reached Classroom; only an output after it failed: say so, keep it
        print(github.error_line("shadergrade", message), flush=True)
        return

    try:
        from .assignment import load_assignment

        most = sum(s.points for s in load_assignment(checked_assignment(folder, pinned)).scenes)
    except Exception:  # whatever kept it from grading may keep this from reading too
        most = 0.0
    try:
        for line in github.write_failure_outputs(message, max_points=most):
            print(line, flush=True)
    except OSError:
        pass  # the runner's files are not writable: the message on stderr is all there is


def validate(*, assignment: str, json_out: bool = False, software: bool = False, mutants: bool = False) -> int:
    """Show which known mistakes the assignment's scenes catch (and, with --mutants, how many
    generated mutants); exit 0 only if all are caught and enough mutants killed."""
    import json

    from .assignment import load_assignment
    from .gl.context import GLContext
    from .grading.session import Session
    from .quality.validate import analyse_mutants, validate_assignment
    from .report import mutants as mutants_report
    from .report import validation

    spec = load_assignment(assignment)
    # Only the shipped reference shaders run here (no student code), so no render server.
    session = Session(GLContext.get(software=software))
    result = validate_assignment(spec, session)
    analysis = analyse_mutants(spec, session, progress=_mutant_progress()) if mutants else None
    if json_out:
        data = validation.as_dict(result)
        if analysis is not None:
            data["mutants"] = mutants_report.as_dict(analysis)
        sys.stdout.write(json.dumps(data, indent=2) + "\n")
    else:
        sys.stdout.write(validation.render(result))
        if analysis is not None:
            sys.stdout.write("\n" + mutants_report.render(analysis))
    ok = result.ok and (analysis is None or analysis.ok)
    return EXIT_PASSED if ok else EXIT_BELOW


def init(*, solution: Path, out: Path, like: str | None = None, assignment_id: str | None = None,
         mutants: bool = False, software: bool = False) -> int:
    """Write an assignment folder from the instructor's solution; validate it. Exit 0 when the
    solution gets full marks on it and validate finds every known mistake caught."""
    import time

    from .authoring.init import run_init
    from .grading.session import Session
    from .grading.worker import Worker
    from .limits import Budget
    from .quality.validate import analyse_mutants, validate_assignment
    from .report import mutants as mutants_report
    from .report import validation

    t0 = time.perf_counter()
    shown = sys.stderr.isatty()

    def progress(step: str) -> None:  # one line, written over on a terminal
        line = f"init {time.perf_counter() - t0:5.1f} s: {step}"
        sys.stderr.write(f"\r\033[K{line}" if shown else line + "\n")
        sys.stderr.flush()

    # the solution may be a student's hand-in: it renders in a render server of its own
    with Worker(software=software).start() as worker:
        worker.gl.begin(Budget(total_cpu_s=None, wall_s=None))
        session = Session(worker.gl)
        result = run_init(solution, out, like=like, session=session, assignment_id=assignment_id, progress=progress)
        progress("validate: the known mistakes on the new scenes")
        checked = validate_assignment(result.assignment, session)
        analysis = analyse_mutants(result.assignment, session, progress=_mutant_progress()) if mutants else None
    if shown:
        sys.stderr.write("\r\033[K")
    lines = [f"shadergrade init: wrote {result.folder / 'assignment.yaml'} ({len(result.assignment.scenes)} scenes) "
             f"in {time.perf_counter() - t0:.1f} s, from the set-up of `{result.base}`"]
    lines += [f"  found: {f.key} = {f.value} ({f.sure}): {f.how}" for f in result.findings
              if not f.key.startswith(("aliases.", "uniforms."))]  # those are questions too
    lines += [f"  QUESTION: {q}" for q in result.questions]
    s = result.solution
    lines.append(f"  the solution on it: {s.points:g}/{s.max_points:g} ({100 * s.score:.1f} %)" +
                 ("" if result.ok else " -- NOT full marks: see the cases below, and the QUESTION lines"))
    if not result.ok:
        lines += [f"    {c.id}: {c.points:g}/{c.max_points:g}" for c in s.cases if c.points < c.max_points]
    sys.stdout.write("\n".join(lines) + "\n\n" + validation.render(checked))
    if analysis is not None:
        sys.stdout.write("\n" + mutants_report.render(analysis))
    ok = result.ok and checked.ok and (analysis is None or analysis.ok)
    return EXIT_PASSED if ok else EXIT_BELOW


def _mutant_progress() -> Callable[[int, int], None]:
    """`validate --mutants`' progress on stderr: a line written over on a terminal, every 10 % else."""
    import time

    t0 = time.perf_counter()
    tty = sys.stderr.isatty()
    last = [-1]

    def show(done: int, total: int) -> None:
        tenth = 10 * done // max(total, 1)
        if not tty and tenth == last[0]:
            return
        last[0] = tenth
        line = f"mutants: {done}/{total} graded in {time.perf_counter() - t0:.0f} s"
        sys.stderr.write(f"\r\033[K{line}" if tty else line + "\n")
        if tty and done + 1 == total:
            sys.stderr.write("\r\033[K")
        sys.stderr.flush()

    return show


def batch(*, submissions: Path, assignment: str | None = None, out: Path = Path("report"), jobs: int | None = None,
          resume: bool = False, shard: str | None = None, images: bool = True, software: bool = False,
          feedback: Path | None = None, lms: str | None = None, lms_sheet: Path | None = None,
          lms_column: str | None = None) -> int:
    """Grade a class: results.jsonl as it goes, then grades.csv and index.html."""
    from .batch import report
    from .batch.run import run_batch
    from .errors import InputError

    if lms_sheet is not None and lms is None:
        raise InputError("--lms-sheet needs --lms canvas|moodle|blackboard: the LMS that exported it")
    if lms is not None and lms_sheet is not None:  # a sheet its LMS would not read fails now, not after grading
        from .batch.lms import read_sheet

        read_sheet(lms, lms_sheet, lms_column or "")
    parts = None
    if shard:
        try:
            k, n = (int(x) for x in shard.split("/"))
            assert 1 <= k <= n
        except (ValueError, AssertionError):
            raise InputError(f"--shard {shard}: give K/N with 1 <= K <= N, e.g. 2/4") from None
        parts = (k, n)
    run = run_batch(submissions=submissions, assignment=assignment or DEFAULT_ASSIGNMENT, out=out, jobs=jobs,
                    resume=resume, shard=parts, images=images, software=software)
    rows = report.read_rows(run.jsonl)
    html, csv_path = report.build(run.jsonl, out, rows)
    sys.stdout.write(f"graded {run.graded} students ({run.skipped} already done) in {run.elapsed_s:.1f} s\n"
                     f"report: {html}\ngrades: {csv_path}\nresults: {run.jsonl}\n")
    if feedback is not None:
        from .report.page import write_feedback

        n = write_feedback(rows, out, feedback)
        sys.stdout.write(f"feedback: {n} pages in {feedback}/, one a student, to hand back\n")
    if lms is not None:
        _lms_export(rows, out, lms, lms_sheet, lms_column)
    if run.machine_faults:  # the machine's fault, not the input's: exit 3, as grade and check say it
        from .errors import MachineError

        return MachineError.exit_code
    return EXIT_INPUT if run.not_graded else EXIT_PASSED  # a run that lost a student never says "all done"


def report_cmd(*, jsonl: Path, out: Path, lms: str | None = None, lms_sheet: Path | None = None,
               lms_column: str | None = None) -> int:
    """Rebuild index.html and grades.csv from a results.jsonl (and an LMS's import file)."""
    from .batch import report
    from .batch.lock import lock
    from .errors import InputError

    if not jsonl.is_file():
        raise InputError(f"{jsonl}: no such file")
    out.mkdir(parents=True, exist_ok=True)
    with lock(out):
        rows = report.read_rows(jsonl)
        html, csv_path = report.build(jsonl, out, rows)
        sys.stdout.write(f"report: {html}\ngrades: {csv_path}\n")
        if lms is not None:
            _lms_export(rows, out, lms, lms_sheet, lms_column)
    return EXIT_PASSED


def _lms_export(rows: Any, out: Path, kind: str, sheet: Path | None, column: str | None) -> None:
    """The file the LMS's own grade import reads, beside grades.csv; who is left out, and why
    (`rows`: report.ClassRows)."""
    from .batch import lms

    name = column or next((r.result.assignment for r in rows.summaries if r.result is not None), "shadergrade")
    done = lms.export(rows, kind, out, column=name, sheet=sheet)
    sys.stdout.write(f"{kind}: {done.path} ({done.written} grades")
    sys.stdout.write(f", filled into {sheet.name})\n" if sheet else ")\n")
    for who in done.unmatched:
        sys.stdout.write(f"  not in the {kind} file: {who}\n")
    if done.not_graded:
        sys.stdout.write(f"  {len(done.not_graded)} students of {sheet.name if sheet else 'the sheet'} have no "
                         f"submission here; their rows are as they came: {', '.join(done.not_graded[:10])}"
                         f"{' ...' if len(done.not_graded) > 10 else ''}\n")


def merge(*, out: Path, shards: list[Path], lms: str | None = None, lms_sheet: Path | None = None,
          lms_column: str | None = None) -> int:
    """Combine shard outputs (each a batch --out folder) into one report (and an LMS's import file)."""
    from .batch import report
    from .batch.lock import lock

    out.mkdir(parents=True, exist_ok=True)
    with lock(out):
        code = _merge(out, shards)
        if lms is not None:
            _lms_export(report.read_rows(out / "results.jsonl"), out, lms, lms_sheet, lms_column)
    return code


def _merge(out: Path, shards: list[Path]) -> int:
    import heapq
    import json
    import shutil

    from .batch import report
    from .errors import InputError

    classes = []
    where: dict[str, Path] = {}
    for shard in shards:
        jsonl = shard / "results.jsonl"
        if not jsonl.is_file():
            raise InputError(f"{shard}: has no results.jsonl; give the --out folders of the shard runs")
        rows = report.read_rows(jsonl)  # a shard --resume repaired: its last line for a student, as report
        for seen in rows.summaries:
            if seen.student in where:  # the same folder twice, or shards of two different splits
                raise InputError(f"{seen.student} is in both {where[seen.student]} and {shard}",
                                 hint="give each shard's --out folder once, all from the same --shard K/N split")
            where[seen.student] = shard
        classes.append(rows)
        if (shard / "students").is_dir() and shard.resolve() != out.resolve():
            shutil.copytree(shard / "students", out / "students", dirs_exist_ok=True)
    from .report.json_report import batch_row_to_dict
    from .version import tool_version

    merged = out / "results.jsonl"
    made = merged.with_name(merged.name + ".merging")  # written aside: a shard's own file may be `merged`
    try:
        with made.open("w", encoding="utf-8") as fh:
            for row in heapq.merge(*classes, key=lambda r: r.student):  # each shard's rows come by student
                fh.write(json.dumps(batch_row_to_dict(row, tool_version=tool_version())) + "\n")
        os.replace(made, merged)
    finally:
        made.unlink(missing_ok=True)
    from .batch import similarity

    fingerprints: dict[str, str] = {}
    reference: list[str] = []
    template = ""
    for shard in shards:  # the whole class compared, across shards
        students, ref, tmpl = similarity.read(shard / "similarity.json")
        fingerprints.update(students)
        reference, template = reference or ref, template or tmpl
    if fingerprints:
        similarity.write(out / "similarity.json", fingerprints, reference=reference, template=template)
    html, csv_path = report.build(out / "results.jsonl", out)
    sys.stdout.write(f"merged {len(where)} students from {len(shards)} shards\nreport: {html}\ngrades: {csv_path}\n")
    return EXIT_PASSED


def gradescope_run(*, zip: Path, submission: Path, output: Path) -> int:
    """Run an autograder zip on a submission as Gradescope would, and say what it gave."""
    from .gradescope_build import run_zip
    from .report import points

    r = run_zip(zip, submission, output)
    tests = [t for t in r.get("tests", []) if isinstance(t, dict) and t.get("max_score")]
    most = sum(t["max_score"] for t in tests)
    sys.stdout.write(f"score {points(float(r.get('score', 0)))}/{points(most)}: "
                     f"{sum(t['status'] == 'passed' for t in tests)} of {len(tests)} scenes passed; "
                     f"results.json written to {output}\n")
    return EXIT_PASSED


def gradescope_build(*, assignment: str, output: Path, wheel: Path | None = None,
                     gradescope_hidden: str = "after_due_date", gradescope_total: str | None = None) -> int:
    """Write Gradescope's autograder zip for an assignment."""
    from .gradescope_build import build
    from .report.visibility import Visibility

    path = build(assignment=assignment, output=output, wheel=wheel,
                 visibility=Visibility(gradescope_hidden, gradescope_total))
    sys.stdout.write(f"wrote {path}: upload it as the autograder of a Gradescope programming assignment\n")
    return EXIT_PASSED


def watch(*, folder: Path = Path("."), assignment: str | None = None, out: Path | None = None,
          software: bool = False, verbose: bool = False) -> int:
    """Grade the folder again each time a shader in it is saved, until Ctrl-C."""
    from . import watch as watching

    if assignment is None:  # the student's own: what their shadergrade.yaml names, else the lecture's
        assignment = checked_assignment(folder) if (folder / "shadergrade.yaml").is_file() else DEFAULT_ASSIGNMENT
    return watching.run(folder, assignment, out=out, software=software, verbose=verbose)


def classroom_build(*, assignment: str, out: Path, wheel: Path | None = None) -> int:
    """Write the assignment's GitHub Classroom template repository, with shadergrade's wheel in it."""
    from .classroom_build import build

    done = build(assignment=assignment, out=out, wheel=wheel)
    sys.stdout.write(f"wrote {done.folder}/: the template repository of a GitHub Classroom assignment\n"
                     f"  shadergrade: {done.wheel.relative_to(done.folder)} (every student graded by this version)\n"
                     f"  assignment: {done.assignment}, pinned in .github/workflows/classroom.yml\n"
                     f"  starting shaders: {done.starting}\n"
                     "Push it as a template repository, list .github/ under the assignment's protected file paths, "
                     "and create the assignment from it (docs/ci.md).\n")
    return EXIT_PASSED


def doctor(*, software: bool = False) -> int:
    """Say whether GL works here, and what to install when it does not."""
    from . import doctor as doc

    return doc.run(software=software)


class _Version(argparse.Action):
    """Reads the version only when asked: importlib.metadata is slow to import."""

    def __call__(self, parser: argparse.ArgumentParser, *_: object) -> None:
        from . import __version__

        sys.stdout.write(f"shadergrade {__version__}\n")
        parser.exit()


OUT_HELP = "write the page (index.html), its PNGs and result.json into this folder"


def _gradescope_visibility(parser: argparse.ArgumentParser, hidden: str, total: str) -> None:
    from .report.visibility import HIDDEN_TESTS, TOTALS

    parser.add_argument(hidden, dest="gradescope_hidden", choices=HIDDEN_TESTS, default="after_due_date",
                        help="when Gradescope shows students the hidden scenes' tests (default: after_due_date, "
                             "which withholds the total until then too; 'hidden' never shows them)")
    parser.add_argument(total, dest="gradescope_total", choices=TOTALS, default=None,
                        help="when Gradescope shows the total while hidden points exist (default: with the hidden "
                             "tests, or after_published where they stay hidden; 'visible' lets anyone subtract)")


def _lms_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--lms", choices=("canvas", "moodle", "blackboard"), default=None,
                        help="also write the file this LMS's grade import reads, beside grades.csv (docs/batch.md)")
    parser.add_argument("--lms-sheet", type=Path, default=None,
                        help="the gradebook (Canvas), grading worksheet (Moodle) or Grade Center file (Blackboard) "
                             "the LMS exported: its rows are kept and the grades filled in")
    parser.add_argument("--lms-column", default=None,
                        help="the assignment's column, as the LMS names it (default: the assignment's id; a new "
                             "column where the sheet has none)")


class _Unbuilt:
    """The options of a command the arguments do not name (`_parser(only=...)`): told to nobody."""

    def __getattr__(self, name: str) -> Callable[..., _Unbuilt]:
        return lambda *_, **__: self


def _named_command(argv: list[str]) -> str | None:
    """The command the arguments name: the first that is no option (the top level has no option
    that takes a value). A name that is none of ours builds no command's options, and argparse
    says which there are, as the whole parser does."""
    return next((a for a in argv if not a.startswith("-")), None)


def _parser(only: str | None = None) -> argparse.ArgumentParser:
    """One meaning per option everywhere: --out/-o a folder of outputs, --output the file a
    --format writes; no abbreviations (a typo is an error, not another option).

    `only`: the command whose options are added; the others are only listed (the help, an
    unknown command's error). Every command's options took 10-13 ms, before a grade can start
    its render server."""
    p = argparse.ArgumentParser(prog="shadergrade", description="Grade GLSL lighting shaders per pixel.",
                                allow_abbrev=False)
    p.add_argument("--version", action=_Version, nargs=0, default=argparse.SUPPRESS, help="print the version and exit")
    sub = p.add_subparsers(dest="command", required=True)

    def command(name: str, text: str) -> argparse.ArgumentParser:
        parser = sub.add_parser(name, help=text, description=text, allow_abbrev=False)
        return parser if only in (None, name) else cast(argparse.ArgumentParser, _Unbuilt())

    software = "force Mesa's llvmpipe (the same grade on every machine)"
    g = command("grade", "grade one submission folder")
    g.add_argument("submission", type=Path, help="folder with the vertex and fragment shader")
    g.add_argument("--assignment", "-a", default=None,
                   help="shipped assignment name (" + ", ".join(shipped_assignments()) + ") or a folder; default: "
                        + DEFAULT_ASSIGNMENT)
    g.add_argument("--json", dest="json_out", action="store_true", help="print the JSON result instead of a table "
                                                                        "(the same as --format json)")
    g.add_argument("--format", dest="fmt", choices=FORMATS, default=None,
                   help="table (default), json, or gradescope (results.json in Gradescope's format)")
    g.add_argument("--output", type=Path, default=None, help="the file --format json|gradescope writes (default: "
                                                             "stdout for json, results.json for gradescope)")
    g.add_argument("--junit", type=Path, default=None, help="also write JUnit XML (a testcase per scene) here")
    g.add_argument("--student", action="store_true", help="student view: hidden scenes only as 'hidden: N points'")
    g.add_argument("--out", "-o", type=Path, default=None, help=OUT_HELP)
    g.add_argument("--software", action="store_true", help=software)
    g.add_argument("--verbose", "-v", action="store_true", help="show details of passing cases and bindings")
    g.add_argument("--no-isolation", dest="isolate", action="store_false", help=argparse.SUPPRESS)
    _gradescope_visibility(g, "--gradescope-hidden", "--gradescope-total")

    c = command("check", "grade this repository against the assignment its workflow pins, or the shipped one its "
                         "shadergrade.yaml names (student view)")
    c.add_argument("folder", nargs="?", type=Path, default=Path("."), help="the submission (default: here)")
    c.add_argument("--assignment", "-a", default=None,
                   help="the assignment, pinned by the course's workflow: a shipped name or a folder outside the "
                        f"repository (also ${PIN_VARIABLE}); default: the shipped name in shadergrade.yaml")
    c.add_argument("--junit", type=Path, default=None, help="also write JUnit XML (a testcase per scene) here")
    c.add_argument("--format", dest="fmt", choices=FORMATS, default=None,
                   help="table (default), json, or gradescope")
    c.add_argument("--output", type=Path, default=None, help="the file --format json|gradescope writes")
    c.add_argument("--out", "-o", type=Path, default=None, help=OUT_HELP)
    c.add_argument("--software", action="store_true", help=software)
    c.add_argument("--verbose", "-v", action="store_true", help="show details of passing cases and bindings")

    w = command("watch", "grade a folder again each time a shader in it is saved (Ctrl-C stops)")
    w.add_argument("folder", nargs="?", type=Path, default=Path("."), help="the submission (default: here)")
    w.add_argument("--assignment", "-a", default=None,
                   help="shipped assignment name or a folder; default: the one shadergrade.yaml names, else "
                        + DEFAULT_ASSIGNMENT)
    w.add_argument("--out", "-o", type=Path, default=None,
                   help="also keep DIR/index.html (the page of grade --out) up to date: open it once, it reloads "
                        "itself after each grade")
    w.add_argument("--software", action="store_true", help=software)
    w.add_argument("--verbose", "-v", action="store_true", help="show details of passing cases and bindings")

    v = command("validate", "show which known mistakes an assignment's scenes catch")
    v.add_argument("assignment", help="shipped assignment name or an assignment folder")
    v.add_argument("--json", dest="json_out", action="store_true", help="print the matrix as JSON")
    v.add_argument("--mutants", action="store_true",
                   help="also grade automatically made wrong versions of the reference (on a 2-core machine about "
                        "30 s for phong, 85 s for learnopengl-multiple-lights; progress on stderr)")
    v.add_argument("--software", action="store_true", help=software)

    i = command("init", "write an assignment folder from the instructor's solution (set-up, names, model and "
                        "constants found from its renders), then validate it")
    i.add_argument("--solution", type=Path, required=True, help="folder with the solution's vertex and fragment shader")
    i.add_argument("--out", "-o", type=Path, required=True, help="the assignment folder to write (a new one)")
    i.add_argument("--like", default=None, choices=shipped_assignments(), metavar="ASSIGNMENT",
                   help="start from this shipped assignment's set-up (default: the one the solution's renders match)")
    i.add_argument("--id", dest="assignment_id", default=None, help="the assignment's id (default: the folder's name)")
    i.add_argument("--mutants", action="store_true", help="also run validate's mutation analysis (30 to 90 s)")
    i.add_argument("--software", action="store_true", help=software)

    b = command("batch", "grade a whole class: JSONL, CSV and an HTML report")
    b.add_argument("submissions", type=Path, help="folder of student folders, zips, or an LMS bulk download")
    b.add_argument("--assignment", "-a", default=None,
                   help="shipped assignment name or a folder; default: " + DEFAULT_ASSIGNMENT)
    b.add_argument("--out", "-o", type=Path, default=Path("report"), help="the report folder (default: report)")
    b.add_argument("--jobs", "-j", type=int, default=None, help="worker processes (default: the CPU count)")
    b.add_argument("--resume", action="store_true", help="grade only students not yet in results.jsonl")
    b.add_argument("--shard", default=None, help="K/N: grade the K-th of N deterministic parts of the class")
    b.add_argument("--no-images", dest="images", action="store_false", help="skip the PNGs")
    b.add_argument("--software", action="store_true", help=software)
    b.add_argument("--feedback", type=Path, default=None,
                   help="also write one self-contained page a student (their view, pictures inside) into this folder")

    _lms_options(b)

    rp = command("report", "rebuild index.html and grades.csv from results.jsonl")
    rp.add_argument("jsonl", type=Path, help="a batch's results.jsonl")
    rp.add_argument("--out", "-o", type=Path, default=Path("report"), help="the report folder (default: report)")
    _lms_options(rp)

    mg = command("merge", "combine the --out folders of sharded batch runs into one report")
    mg.add_argument("shards", type=Path, nargs="+", help="the shards' --out folders")
    mg.add_argument("--out", "-o", type=Path, default=Path("report"), help="the report folder (default: report)")
    _lms_options(mg)

    gs = command("gradescope", "Gradescope: build the autograder zip")
    gs_sub = gs.add_subparsers(dest="gradescope_command", required=True)
    gb = gs_sub.add_parser("build", help="write the autograder zip (setup.sh, run_autograder, the wheel)",
                           allow_abbrev=False)
    gb.add_argument("--assignment", "-a", default=DEFAULT_ASSIGNMENT, help="shipped assignment name or a folder")
    gb.add_argument("--output", type=Path, default=Path("autograder.zip"),
                    help="the zip to write (default: autograder.zip)")
    gb.add_argument("--wheel", type=Path, default=None,
                    help="the shadergrade wheel to ship (default: built from the source tree, or packed from this "
                         "installation)")
    _gradescope_visibility(gb, "--hidden-tests", "--total")
    gr = gs_sub.add_parser("run", help="run a built autograder zip here, as Gradescope would, on one submission",
                           allow_abbrev=False)
    gr.add_argument("zip", type=Path, help="the autograder zip")
    gr.add_argument("submission", type=Path, help="the folder a student would upload")
    gr.add_argument("--output", type=Path, default=Path("results.json"),
                    help="where to copy its results.json (default: results.json)")

    cr = command("classroom", "GitHub Classroom: build the assignment's template repository")
    cr_sub = cr.add_subparsers(dest="classroom_command", required=True)
    cb = cr_sub.add_parser("build", help="write the template repository (shaders, workflow, shadergrade's wheel)",
                           allow_abbrev=False)
    cb.add_argument("--assignment", "-a", default=DEFAULT_ASSIGNMENT, help="shipped assignment name or a folder")
    cb.add_argument("--out", "-o", type=Path, required=True, help="the new folder to write the repository into")
    cb.add_argument("--wheel", type=Path, default=None,
                    help="the shadergrade wheel to ship (default: built from the source tree, or packed from this "
                         "installation)")

    d = command("doctor", "check that headless OpenGL works here")
    d.add_argument("--software", action="store_true", help=software)
    return p


def _check_options(parser: argparse.ArgumentParser, args: dict[str, Any]) -> None:
    """Options that need another: an error, not silently ignored."""
    fmt = args.get("fmt")
    if args.get("json_out") and fmt not in (None, "json") and "submission" in args:
        parser.error("--json and --format {} disagree: give one".format(fmt))
    if args.get("output") is not None and args.get("command") in ("grade", "check") \
            and (fmt or ("json" if args.get("json_out") else "table")) == "table":
        parser.error("--output needs --format json or --format gradescope (or --json); "
                     "for the page and pictures, give --out DIR")


# on GitHub Actions, the commands that print students' names and no annotation of ours: every line
# of theirs is made inert (`grade` and `check` print their annotations apart, the rest inert)
_INERT_COMMANDS = ("batch", "report", "merge", "validate")

_exits_after = False  # run(): the process ends with the command (a render server is not waited for)


def run(argv: list[str] | None = None) -> int:
    """The console script: main(), then a quick exit.

    Everything is written and flushed by then; skipping the interpreter's teardown of numpy and
    friends saves a noticeable part of a grade that takes a third of a second.
    """
    global _exits_after
    _exits_after = True
    # numpy's OpenBLAS starts a thread per core at import, and each spins waiting for work for a
    # while: about 200 ms of CPU in a grade's first half second, taken from the core the render
    # server starts on. Nothing here multiplies matrices big enough to want threads; a user's own
    # setting stands. Set before anything imports numpy (the render server and workers inherit it).
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    code = main(argv)
    sys.stdout.flush()
    sys.stderr.flush()
    from . import dataclass_code

    dataclass_code.save()  # os._exit skips atexit: the methods compiled on a first run are kept now
    os._exit(code)


def main(argv: list[str] | None = None) -> int:
    parser = _parser(_named_command(sys.argv[1:] if argv is None else argv))
    args = vars(parser.parse_args(argv))
    _check_options(parser, args)
    command = args.pop("command")
    streams = sys.stdout, sys.stderr
    if os.environ.get("GITHUB_ACTIONS") == "true" and command in _INERT_COMMANDS:
        from .report.runner import InertStream

        sys.stdout, sys.stderr = InertStream(sys.stdout), InertStream(sys.stderr)
    try:
        return _main(command, args)
    finally:
        if (sys.stdout, sys.stderr) != streams:
            sys.stdout.flush()
            sys.stderr.flush()
            sys.stdout, sys.stderr = streams


def _main(command: str, args: dict[str, Any]) -> int:
    code, message = _dispatch(command, args)
    if message is not None:
        if os.environ.get("GITHUB_ACTIONS") == "true":  # a folder or file name is the student's text
            from .report.runner import inert

            message = inert(message)
        sys.stderr.write(message)
        if command == "check":
            _check_failed(args.get("folder") or Path("."), message.removeprefix("shadergrade: ").strip(),
                          args.get("assignment"))
    return code


def _dispatch(command: str, args: dict[str, Any]) -> tuple[int, str | None]:
    """Run a command: its exit code, and what to tell the user when it could not do its job."""
    commands: dict[str, Callable[..., int]] = {
        "grade": grade, "watch": watch, "validate": validate, "init": init, "check": check, "batch": batch,
        "report": report_cmd, "merge": merge, "gradescope": gradescope_build, "classroom": classroom_build,
        "doctor": doctor}
    try:
        if args.pop("gradescope_command", None) == "run":
            return gradescope_run(**args), None
        args.pop("classroom_command", None)
        return commands[command](**args), None
    except HarnessError as exc:
        return exc.exit_code, f"shadergrade: {exc}\n"
    except KeyboardInterrupt:
        return 130, None
    except OSError as exc:
        if exc.errno in MACHINE_ERRNOS:  # the disk, not the user's paths, and not our bug
            from .errors import MachineError

            fault = MachineError(f"cannot write {exc.filename or 'an output'}: {exc.strerror}",
                                 hint="free some space and run it again")
            return fault.exit_code, f"shadergrade: {fault}\n"
        if exc.filename is None:
            return EXIT_INTERNAL, _internal_error(exc)
        # the file system said no (a missing or read-only folder, a full disk): the user's to fix
        return OutputError.exit_code, \
            f"shadergrade: {OutputError(f'cannot use {exc.filename}: {exc.strerror}', hint=_OS_HINT)}\n"
    except Exception as exc:  # a bug of ours
        return EXIT_INTERNAL, _internal_error(exc)


_OS_HINT = "check that the folder exists and can be written, and that the disk is not full"


def _internal_error(exc: BaseException) -> str:
    """Say plainly that it is our bug, without a traceback wall (SHADERGRADE_DEBUG=1 shows it)."""
    import traceback

    if os.environ.get("SHADERGRADE_DEBUG"):
        traceback.print_exc()
    return (f"shadergrade: internal error ({type(exc).__name__}: {exc}). This is a bug in shadergrade, not in "
            "your shader; please report it with the output of `SHADERGRADE_DEBUG=1 shadergrade ...`.\n")
