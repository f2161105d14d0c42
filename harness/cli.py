"""The command line: one subcommand, one keyword-only function (design §1, §8).

Exit codes: 0 passed; 1 graded but below the passing score; 2 bad input (unreadable submission,
invalid scene); 3 environment error (no GL); 4 a bug of ours. Documented in README.md.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from harness.errors import HarnessError

EXIT_PASSED, EXIT_BELOW, EXIT_INPUT, EXIT_ENV, EXIT_INTERNAL = 0, 1, 2, 3, 4


def grade(*, submission: Path, assignment: str | None = None, json_out: bool = False, out: Path | None = None,
          software: bool = False, isolate: bool = True, verbose: bool = False) -> int:
    """Grade one submission folder; print the table (or JSON); write PNGs into `out`."""
    # Fork the render server early: its EGL start-up overlaps with parsing the YAML here. numpy
    # and the GL module (without moderngl) are imported first, since both sides need them.
    import harness.render  # noqa: F401
    from harness.worker import Worker, grade_inline

    worker = Worker(software=software).start() if isolate else None
    try:
        from harness.assignment import load_assignment
        from harness.submission import load_submission

        spec = load_assignment(assignment)
        sub = load_submission(submission, spec.spec.files)
        if worker is not None:
            result, images = worker.grade(spec, sub, images=out is not None)
        else:
            result, images = grade_inline(spec, sub, software=software, images=out is not None)
    finally:
        if worker is not None:
            worker.close()
    from harness.report import json_report, terminal

    if out is not None:
        from harness.report.artifacts import write_artifacts

        result = write_artifacts(result, images, out)
        (out / "result.json").write_text(json_report.dumps(result) + "\n", encoding="utf-8")
    if json_out:
        sys.stdout.write(json_report.dumps(result) + "\n")
    else:
        terminal.print_result(result, verbose=verbose)
        if out is not None:
            sys.stdout.write(f"images and result.json written to {out}/\n")
    if any(e.kind == "input" for e in result.errors):
        return EXIT_INPUT
    return EXIT_PASSED if result.passed else EXIT_BELOW


def validate(*, assignment: str, json_out: bool = False, software: bool = False) -> int:
    """Show which known mistakes the assignment's scenes catch; exit 0 only if all are caught."""
    from harness.assignment import load_assignment
    from harness.grade import Renderer
    from harness.render import GLContext
    from harness.report import validation
    from harness.validate import validate_assignment

    spec = load_assignment(assignment)
    # Only the shipped reference shaders run here (no student code), so no render server.
    result = validate_assignment(spec, Renderer(GLContext.get(software=software)))
    sys.stdout.write(validation.dumps(result) + "\n" if json_out else validation.render(result))
    return EXIT_PASSED if result.ok else EXIT_BELOW


def doctor(*, software: bool = False) -> int:
    """Say whether GL works here, and what to install when it does not."""
    from harness import doctor as doc

    return doc.run(software=software)


class _Version(argparse.Action):
    """Reads the version only when asked: importlib.metadata is slow to import."""

    def __call__(self, parser: argparse.ArgumentParser, *_: object) -> None:
        from harness import __version__

        sys.stdout.write(f"shadergrade {__version__}\n")
        parser.exit()


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="shadergrade", description="Grade GLSL lighting shaders per pixel.")
    p.add_argument("--version", action=_Version, nargs=0, default=argparse.SUPPRESS, help="print the version and exit")
    sub = p.add_subparsers(dest="command", required=True)

    g = sub.add_parser("grade", help="grade one submission folder")
    g.add_argument("submission", type=Path, help="folder with the vertex and fragment shader")
    g.add_argument("--assignment", "-a", default=None,
                   help="shipped assignment name (phong, phong-diffuse, gouraud, gouraud-diffuse) or a folder; "
                        "default: phong")
    g.add_argument("--json", dest="json_out", action="store_true", help="print the JSON result instead of a table")
    g.add_argument("--out", "-o", type=Path, default=None, help="write PNGs and result.json into this folder")
    g.add_argument("--software", action="store_true", help="force Mesa llvmpipe (reproducible grades)")
    g.add_argument("--verbose", "-v", action="store_true", help="show details of passing cases and bindings")
    g.add_argument("--no-isolation", dest="isolate", action="store_false", help=argparse.SUPPRESS)

    v = sub.add_parser("validate", help="show which known mistakes an assignment's scenes catch")
    v.add_argument("assignment", help="shipped assignment name or an assignment folder")
    v.add_argument("--json", dest="json_out", action="store_true", help="print the matrix as JSON")
    v.add_argument("--software", action="store_true", help="force Mesa llvmpipe")

    d = sub.add_parser("doctor", help="check that headless OpenGL works here")
    d.add_argument("--software", action="store_true")
    return p


def run(argv: list[str] | None = None) -> int:
    """The console script: main(), then a quick exit.

    Everything is written and flushed by then; skipping the interpreter's teardown of numpy and
    friends saves a noticeable part of a grade that takes a third of a second.
    """
    code = main(argv)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def main(argv: list[str] | None = None) -> int:
    args = vars(_parser().parse_args(argv))
    command = args.pop("command")
    try:
        if command == "grade":
            return grade(**args)
        if command == "validate":
            return validate(**args)
        return doctor(**args)
    except HarnessError as exc:
        sys.stderr.write(f"shadergrade: {exc}\n")
        return exc.exit_code
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # a bug of ours: say so plainly, without a traceback wall
        import traceback

        sys.stderr.write(f"shadergrade: internal error ({type(exc).__name__}: {exc}). This is a bug in "
                         "shadergrade, not in your shader; please report it with the output of "
                         "`SHADERGRADE_DEBUG=1 shadergrade ...`.\n")
        if os.environ.get("SHADERGRADE_DEBUG"):
            traceback.print_exc()
        return EXIT_INTERNAL
