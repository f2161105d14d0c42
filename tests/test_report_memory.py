"""The class report goes through results.jsonl a row at a time (issue 29, point 4): it keeps a
summary of each student and reads the whole rows again for the page's sections, so its memory
does not grow with the rows. No GL, no subprocesses: rows made here, of the size real ones are."""

from __future__ import annotations

import gc
import json
import tracemalloc

import pytest

from shadergrade.batch import report
from shadergrade.batch.lines import read_jsonl
from shadergrade.errors import InputError
from shadergrade.glsl import SourceProblem
from shadergrade.report.json_report import batch_row_to_dict
from shadergrade.results import (
    BatchRow,
    BoundName,
    CaseResult,
    Diagnosis,
    GradeResult,
    Status,
    TermResult,
    WorstPixel,
    phrase,
)


def heavy_row(student: str, points: float = 7.5) -> BatchRow:
    """A failing student's row as a batch writes it: eight scenes, each with its term checks, a
    reason, details and a diagnosis (about 20 kB of JSON: a batch's lines are 19 kB on average)."""
    cases = tuple(CaseResult(
        f"{k:02d}-scene", f"scene {k}", Status.FAIL, points, 10.0, match_fraction=0.75, pixels=40000,
        coverage_errors=12, mean_abs_error=3.5, max_abs_error=90, rmse=7.25,
        worst_pixel=WorstPixel(10, 20, (1, 2, 3), (4, 5, 6)), variant="default",
        terms=tuple(TermResult(t, True, True, 0.5, 0.5, Status.FAIL) for t in ("ambient", "diffuse", "specular")),
        why=phrase("terms-wrong", terms=("specular",), missing=False, fraction=0.5),
        details=(phrase("term-factor", term="specular", factor=1.5),
                 phrase("highlight-size", ratio=2.0, exponent=16.0, shininess=32.0)),
        diagnosis=(Diagnosis("reflect-sign", "reflect's incident vector has the wrong sign",
                             "reflect(-L, N) takes the vector from the light to the surface" * 3, 0.9, 0.8),))
        for k in range(8))
    result = GradeResult(assignment="phong", submission=f"/class/{student}", cases=cases, passing_score=0.8,
                         errors=(), warnings=(SourceProblem("phong.frag", 3, "unused uniform " * 20, "contract"),),
                         bindings=tuple(BoundName(r, f"u{r}", "vec3", False, False, r == "ka")
                                        for r in ("ka", "kd", "ks", "light")))
    return BatchRow(student=student, result=result, source=f"{student}/")


def write(path, rows) -> None:
    path.write_text("".join(json.dumps(batch_row_to_dict(r)) + "\n" for r in rows), encoding="utf-8")


def peak_of_a_report(tmp_path, n: int) -> tuple[int, int]:
    """(the peak bytes a report of n students allocates, the bytes of one line)."""
    jsonl = tmp_path / f"class{n}" / "results.jsonl"
    jsonl.parent.mkdir()
    write(jsonl, [heavy_row(f"s{i:04d}", points=i % 11) for i in range(n)])
    # A collection first: it empties the interpreter's free lists, which would otherwise hand out
    # a varying share of the report's tuples, floats and dicts without an allocation tracemalloc
    # sees (the peaks then moved by 2x between runs of one process)
    gc.collect()
    tracemalloc.start()
    try:
        report.build(jsonl, tmp_path / f"out{n}")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return peak, len(jsonl.read_bytes()) // n


def test_a_report_keeps_a_summary_a_student_not_the_students_row(tmp_path):
    peak_of_a_report(tmp_path, 3)  # the template compiled, the modules imported: no class's share
    small, _ = peak_of_a_report(tmp_path, 10)
    large, line = peak_of_a_report(tmp_path, 110)
    per_student = (large - small) / 100
    # a row held as the model took more than twice its line: a report that held the rows grew by
    # 52 kB a student of these (20.5 kB lines); with summaries, by 5.2 kB as measured here (5.95
    # before their repeated text was interned, and about 22 kB with the cyclic garbage the phrase
    # codec's closures made before: results._phrase_read)
    assert line > 10_000
    assert per_student < 0.3 * line, (per_student, line)


def test_the_rows_read_again_are_the_latest_lines_in_the_order_of_the_summaries(tmp_path, capsys):
    jsonl = tmp_path / "results.jsonl"
    rows = [heavy_row("bea"), heavy_row("al"), heavy_row("bea", points=2.0), heavy_row("cy")]
    lines = [json.dumps(batch_row_to_dict(r)) for r in rows]
    # a CRLF line, a lone CR between two rows (str.splitlines breaks there, as the report always
    # read it), a line cut off, and a blank one
    jsonl.write_bytes((lines[0] + "\r\n" + lines[1] + "\r" + lines[2] + "\n" + lines[3][:500] + "\n\n"
                       + lines[3] + "\n").encode())
    read = report.read_rows(jsonl)
    assert [s.student for s in read.summaries] == ["al", "bea", "cy"] and len(read) == 3
    assert "line 4: not complete JSON" in capsys.readouterr().err
    expected = [batch_row_to_dict(r) for r in (rows[1], rows[2], rows[3])]
    assert [batch_row_to_dict(r) for r in read] == expected
    assert [batch_row_to_dict(r) for r in read] == expected  # as often as it is gone through
    assert [s.result.points for s in read.summaries if s.result] == [7.5 * 8, 2.0 * 8, 7.5 * 8]
    assert [batch_row_to_dict(r) for r in read_jsonl(jsonl)] == [batch_row_to_dict(r) for r in rows]


def test_a_file_that_changes_under_the_report_is_told_not_shown_half_old(tmp_path):
    jsonl = tmp_path / "results.jsonl"
    write(jsonl, [heavy_row("al"), heavy_row("bea")])
    read = report.read_rows(jsonl)
    with jsonl.open("a", encoding="utf-8") as fh:
        fh.write(json.dumps(batch_row_to_dict(heavy_row("cy"))) + "\n")
    with pytest.raises(InputError, match="changed while the report was made"):
        list(read)


def test_a_results_file_that_is_not_there_reads_as_no_rows(tmp_path):
    read = report.read_rows(tmp_path / "results.jsonl")
    assert read.summaries == () and list(read) == [] and len(read) == 0


def test_writing_and_reading_rows_leaves_no_garbage_for_the_cyclic_collector(tmp_path):
    """A batch writes a line per student and a report reads each line twice: garbage in cycles
    there (the phrase codec's recursive closures made one per phrase, about 17 kB a row) is freed
    only when the cyclic collector runs, so the report's peak grew with the class between runs."""
    jsonl = tmp_path / "results.jsonl"
    rows = [heavy_row("al"), heavy_row("bea", points=2.0)]
    write(jsonl, rows)  # the codec's readers and writers made once, outside the count
    list(report.read_rows(jsonl))
    gc.collect()
    gc.set_debug(gc.DEBUG_SAVEALL)
    try:
        write(jsonl, rows)
        read = report.read_rows(jsonl)
        assert [batch_row_to_dict(r) for r in read] == [batch_row_to_dict(r) for r in rows]
        assert [batch_row_to_dict(r) for r in read_jsonl(jsonl)] == [batch_row_to_dict(r) for r in rows]
        del read
        gc.collect()
        kinds = sorted({type(o).__name__ for o in gc.garbage})
        assert not gc.garbage, f"{len(gc.garbage)} objects in cycles: {kinds}"
    finally:
        gc.set_debug(0)
        gc.garbage.clear()
