"""Grades back into the LMS (issue 28, point 1): the file each LMS's grade import reads, read here
by that import's own rules, from scratch and filled into a file the LMS exported.

Each reader below follows its LMS's importer, cited at the reader. The exported files are laid
out as each LMS writes them: Canvas's gradebook export (its header, the Points Possible row,
read-only total columns), Moodle's grading worksheet ("Download grading worksheet", with the
offline feedback plugin's columns), Blackboard's Grade Center download (comma-delimited .csv, and
the tab-delimited UTF-16 .xls it offers by default).
"""

from __future__ import annotations

import csv
import io
import json
import re
from datetime import datetime, timezone

import pytest

from conftest import cli
from shadergrade.batch import lms
from shadergrade.errors import InputError
from shadergrade.results import BatchRow, CaseResult, GradeResult, LmsId, Status


def graded(points_: float, hidden: float | None = None) -> GradeResult:
    cases = [CaseResult("01-sphere", "", Status.PARTIAL if points_ < 40 else Status.PASS, points_, 40.0)]
    if hidden is not None:
        cases.append(CaseResult("02-secret", "", Status.PARTIAL, hidden, 40.0, hidden=True))
    return GradeResult(assignment="phong", submission="s", cases=tuple(cases), errors=(), warnings=(), bindings=(),
                       passing_score=0.8)


def row(student: str, points_: float, who: LmsId | None, hidden: float | None = None) -> BatchRow:
    return BatchRow(student=student, result=graded(points_, hidden), lms=who, source=f"{student}/")


def read_csv(data: bytes, delimiter: str = ",") -> list[list[str]]:
    text = data.decode("utf-16") if data[:2] in (b"\xff\xfe", b"\xfe\xff") else data.decode("utf-8-sig")
    return list(csv.reader(io.StringIO(text, newline=""), delimiter=delimiter))


# --- Canvas -----------------------------------------------------------------------------------
# canvas-lms lib/gradebook_importer.rb: header? needs row[0] to include "Student" and row[1] "ID",
# and the last student column (after SIS User ID, SIS Login ID) to match /Section/; columns named
# Current/Final Score/Points/Grade are not assignments; "Title (id)" is an existing assignment
# (Assignment.title_and_id), any other header a new one; a row whose first cell includes
# "Points Possible", or that is all Muted, is no student; process_student matches the ID column
# (Canvas's user id) first, then the SIS User ID, the SIS Login ID, and last the name.

CANVAS_EXPORT = (
    "Student,ID,SIS User ID,SIS Login ID,Section,Lab 1 (1001),Lab 3: Phong (1003),Current Points,Final Points,"
    "Current Score,Final Score\r\n"
    "    Points Possible,,,,,10.00,80.00,(read only),(read only),(read only),(read only)\r\n"
    '"Doe, Jane",12345,s001,jdoe,CS 101,9.00,,9.00,9.00,90.00,10.00\r\n'
    '"Roe, Sam",22222,s002,sroe,CS 101,7.50,,7.50,7.50,75.00,8.33\r\n'
    '"Poe, Al",33333,s003,apoe,CS 101,10.00,,10.00,10.00,100.00,11.11\r\n'
)
NON_ASSIGNMENT = re.compile("Current Score|Current Points|Current Grade|Final Score|Final Points|Final Grade|Override")


def canvas_import(data: bytes, users: dict[str, str]) -> dict[tuple[str, str], str]:
    """{(user name, assignment title): grade} as Canvas's importer reads `data` (rules above);
    `users` is the course: Canvas user id -> name."""
    rows = read_csv(data, ";" if data.count(b";") > data.count(b",") else ",")
    header = rows[0]
    assert "Student" in header[0] and "ID" in header[1], header
    students = 5 if re.search(r"SIS\s+User\s+ID", header[2]) and re.search(r"SIS\s+Login\s+ID", header[3]) else 3
    assert re.search("Section", header[students - 1]), header
    columns = {i: (m.group(1) if (m := re.fullmatch(r"(.*)\s\((\d+)\)", h)) else h)
               for i, h in enumerate(header) if i >= students and not NON_ASSIGNMENT.search(h)}
    grades = {}
    by_name = {name: uid for uid, name in users.items()}
    for r in rows[1:]:
        if "Points Possible" in r[0] or all(re.fullmatch(r"\s*(Muted)?\s*", c, re.I) for c in r):
            continue
        uid = r[1] if r[1] in users else by_name.get(r[0])  # the ID first; the name only without one
        assert uid is not None, f"Canvas makes a new student of {r}"
        for i, title in columns.items():
            if r[i].strip():
                grades[(users[uid], title)] = r[i].strip()
    return grades


CANVAS_USERS = {"12345": "Doe, Jane", "22222": "Roe, Sam", "33333": "Poe, Al"}


def canvas_rows() -> list[BatchRow]:
    return [row("doejane_12345", 40.0, LmsId("canvas", "12345", "67890", name="doejane")),
            row("roesam_22222", 29.86, LmsId("canvas", "22222", "33333", late=True, name="roesam")),
            row("folder_student", 12.0, None),  # a folder, no Canvas id: left out, never matched by name
            row("Doe_Jane_1000001", 5.0, LmsId("moodle", "1000001", name="Doe, Jane"))]  # another LMS's: left out


def test_canvas_file_from_scratch_is_read_by_canvas_as_each_students_grade(tmp_path):
    done = lms.export(canvas_rows(), "canvas", tmp_path, column="Lab 3: Phong")
    data = done.path.read_bytes()
    assert read_csv(data)[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "Lab 3: Phong"]
    assert read_csv(data)[1][0] == "Points Possible" and read_csv(data)[1][-1] == "40"
    assert canvas_import(data, CANVAS_USERS) == {("Doe, Jane", "Lab 3: Phong"): "40",
                                                 ("Roe, Sam", "Lab 3: Phong"): "29.86"}
    assert done.written == 2 and [u.split(" ")[0] for u in done.unmatched] == ["folder_student", "Doe_Jane_1000001"]
    assert "no Canvas id" in done.unmatched[0]


def test_canvas_export_round_trips_with_only_the_assignments_column_filled(tmp_path):
    sheet = tmp_path / "export.csv"
    sheet.write_bytes(b"\xef\xbb\xbf" + CANVAS_EXPORT.encode())  # Canvas's export carries a BOM
    before = canvas_import(sheet.read_bytes(), CANVAS_USERS)
    done = lms.export(canvas_rows(), "canvas", tmp_path, column="Lab 3: Phong", sheet=sheet)
    data = done.path.read_bytes()
    assert data.startswith(b"\xef\xbb\xbf")
    after = canvas_import(data, CANVAS_USERS)
    changed = {k: v for k, v in after.items() if before.get(k) != v}
    assert changed == {("Doe, Jane", "Lab 3: Phong"): "40", ("Roe, Sam", "Lab 3: Phong"): "29.86"}
    assert all(after[k] == v for k, v in before.items())  # Lab 1 and the totals as they came
    old, new = read_csv(sheet.read_bytes()), read_csv(data)
    assert [r[:6] + r[7:] for r in old] == [r[:6] + r[7:] for r in new]  # every other cell byte for byte
    assert done.not_graded == ("33333",)  # Poe, Al handed nothing in: left as he was
    # the assignment's column found by its title before Canvas's id, or a new one made
    again = lms.export(canvas_rows(), "canvas", tmp_path, column="Lab 4", sheet=sheet)
    assert read_csv(again.path.read_bytes())[0][-1] == "Lab 4" and read_csv(again.path.read_bytes())[1][-1] == "40"
    assert canvas_import(again.path.read_bytes(), CANVAS_USERS)[("Roe, Sam", "Lab 4")] == "29.86"


def test_canvas_semicolon_export_stays_semicolon(tmp_path):
    sheet = tmp_path / "export.csv"
    sheet.write_text("\r\n".join(";".join(next(csv.reader([line]))) for line in CANVAS_EXPORT.splitlines()
                                 if "Doe" not in line and "Roe" not in line and "Poe" not in line)
                     + "\r\nDoe Jane;12345;s001;jdoe;CS 101;9,00;;;;;\r\n")
    done = lms.export(canvas_rows(), "canvas", tmp_path, column="Lab 3: Phong", sheet=sheet)
    assert done.path.read_text().splitlines()[2] == "Doe Jane;12345;s001;jdoe;CS 101;9,00;40;;;;"
    assert done.written == 1 and "22222 is not in export.csv" in done.unmatched[-1]


# --- Moodle -----------------------------------------------------------------------------------
# mod/assign/feedback/offline/importgradeslib.php: init() finds the columns named exactly "Grade",
# "Identifier" (get_string('recordid', 'assign')) and "Last modified (grade)", and fails without
# any of them; next() strips strlen("Participant ") from the identifier and maps the rest with
# get_user_id_for_uniqueid (the participant id, which "Download all submissions" names, is not
# the user id); feedback columns by the plugins' field names ("Feedback comments").
# locallib.php process_import_grades: a grade is skipped when Moodle's own was modified more than
# 60 s after the sheet's "Last modified (grade)" (strtotime), or when it is empty or negative.

MOODLE_EXPORT = (
    'Identifier,"Full name","Email address",Status,Grade,"Maximum Grade","Grade can be changed",'
    '"Last modified (submission)","Last modified (grade)","Feedback comments"\n'
    '"Participant 1000001","Ann Lee",ann@example.edu,"Submitted for grading",,80.00,Yes,'
    '"Monday, 4 March 2024, 9:00 AM",-,\n'
    '"Participant 1000002","Bo Chen",bo@example.edu,"Submitted for grading",,80.00,Yes,'
    '"Monday, 4 March 2024, 9:10 AM",-,\n'
    '"Participant 1000003","Cy Dee",cy@example.edu,"No submission",,80.00,Yes,-,-,\n'
)
MOODLE_PARTICIPANTS = {"1000001": 17, "1000002": 42, "1000003": 7}  # the assignment's unique id -> user id
MOODLE_USERS = {17: "Ann Lee", 42: "Bo Chen", 7: "Cy Dee", 1000001: "Someone Else"}


def moodle_import(data: bytes, graded_at: dict[int, float] | None = None) -> dict[str, tuple[str, str]]:
    """{user's name: (grade, feedback)} as Moodle's offline import reads `data` (rules above);
    `graded_at`: when Moodle's own grade of a user was last modified."""
    rows = read_csv(data)
    header = rows[0]
    index = {name: header.index(name) for name in ("Identifier", "Grade", "Last modified (grade)")}
    comments = header.index("Feedback comments") if "Feedback comments" in header else None
    out = {}
    for r in rows[1:]:
        uid = MOODLE_PARTICIPANTS.get(r[index["Identifier"]][len("Participant "):])
        if uid is None:
            continue
        grade = r[index["Grade"]]
        stamp = r[index["Last modified (grade)"]]
        try:
            modified = datetime.fromisoformat(stamp).timestamp()
        except ValueError:
            modified = 0.0  # strtotime("-") is false
        stale = graded_at is not None and uid in graded_at and graded_at[uid] > modified + 60
        if grade == "" or float(grade) < 0 or stale:
            continue
        out[MOODLE_USERS[uid]] = (grade, r[comments] if comments is not None else "")
    return out


def moodle_rows() -> list[BatchRow]:
    return [row("Ann_Lee_1000001", 40.0, LmsId("moodle", "1000001", name="Ann Lee"), hidden=6.67),
            row("Bo_Chen_1000002", 12.5, LmsId("moodle", "1000002", name="Bo Chen")),
            row("kwu", 40.0, LmsId("blackboard", "kwu"))]


def test_moodle_worksheet_from_scratch_grades_the_participant_not_the_user_id(tmp_path):
    done = lms.export(moodle_rows(), "moodle", tmp_path, column="phong")
    seen = moodle_import(done.path.read_bytes())
    # 1000001 is Ann's participant id; the user whose id is 1000001 gets nothing
    assert {k: v[0] for k, v in seen.items()} == {"Ann Lee": "46.67", "Bo Chen": "12.5"}
    assert "Someone Else" not in seen
    comment = seen["Ann Lee"][1]
    assert comment.startswith("shadergrade: 46.67/80 points; 01-sphere: pass, 40/40")
    assert "02-secret" not in comment and "; hidden: 40 points" in comment  # the student's view of hidden scenes
    # written now: a grade Moodle holds from an hour ago is replaced, one from tomorrow is not
    now = datetime.now(timezone.utc).timestamp()
    assert set(moodle_import(done.path.read_bytes(), {17: now - 3600, 42: now + 86400})) == {"Ann Lee"}
    assert done.unmatched == ("kwu (no Moodle id: graded from a blackboard download)",)


def test_moodle_worksheet_round_trips_with_grades_and_feedback_filled(tmp_path):
    sheet = tmp_path / "Grades-Lab 3.csv"
    sheet.write_text(MOODLE_EXPORT)
    done = lms.export(moodle_rows(), "moodle", tmp_path, column="phong", sheet=sheet)
    seen = moodle_import(done.path.read_bytes())
    assert {k: v[0] for k, v in seen.items()} == {"Ann Lee": "46.67", "Bo Chen": "12.5"}
    old, new = read_csv(sheet.read_bytes()), read_csv(done.path.read_bytes())
    assert [[c for i, c in enumerate(r) if i not in (4, 9)] for r in old] == \
        [[c for i, c in enumerate(r) if i not in (4, 9)] for r in new]  # all but Grade and Feedback as they came
    assert new[3][4] == "" and done.not_graded == ("Participant 1000003",)
    (tmp_path / "bad.csv").write_text("Identifier,Full name,Grade\n")
    with pytest.raises(InputError, match=r"needs the columns Identifier, Grade, Last modified \(grade\); "
                                         r"it has no Last modified \(grade\)"):
        lms.export(moodle_rows(), "moodle", tmp_path, column="phong", sheet=tmp_path / "bad.csv")


def test_moodle_feedback_is_escaped_html():
    evil = GradeResult(assignment="phong", submission="s", errors=(), warnings=(), bindings=(), passing_score=0.8,
                       cases=(CaseResult("<script>x</script>", "", Status.PASS, 1.0, 1.0),))
    assert "<script>" not in lms.feedback(evil) and "&lt;script&gt;" in lms.feedback(evil)


# --- Blackboard -------------------------------------------------------------------------------
# Blackboard Learn, "Uploading External Grade Center Items" (library.blackboard.com): each student
# is identified by User Name (the Username column), each existing column by its Column ID (after
# "|" in the header); a column without one makes a new column; the file has a header row, then a
# record per line; comma-delimited (.csv) data has each value within quotes, tab-delimited (.xls)
# data does not need them.

BLACKBOARD_EXPORT = (
    '"Last Name","First Name","Username","Student ID","Last Access","Availability",'
    '"Lab 3 [Total Pts: 80 Score] |123456","Weighted Total [Total Pts: up to 0 Percentage] |123450"\r\n'
    '"Wu","Kim","kwu","s100","2024-03-03 10:00:00","Available","",""\r\n'
    '"Ng","Lu","lng","s101","2024-03-03 11:00:00","Available","",""\r\n'
)


def blackboard_upload(data: bytes, delimiter: str) -> dict[tuple[str, str], str]:
    """{(username, column id or 'new: name'): value} as the Grade Center upload reads `data`."""
    if delimiter == ",":  # every value within quotes
        for line in data.decode("utf-8-sig").splitlines():
            assert re.fullmatch(r'"[^"]*"(,"[^"]*")*', line), line
    rows = read_csv(data, delimiter)
    header = rows[0]
    user = header.index("Username")
    fixed = {"Last Name", "First Name", "Username", "Student ID", "Last Access", "Availability"}
    columns = {i: (f"id {m.group(1)}" if (m := re.search(r"\|\s*(\d+)\s*$", h)) else f"new: {h}")
               for i, h in enumerate(header) if h not in fixed}
    return {(r[user], c): r[i] for r in rows[1:] for i, c in columns.items() if r[i]}


def blackboard_rows() -> list[BatchRow]:
    return [row("kwu", 40.0, LmsId("blackboard", "kwu", "2024-03-02-18-30-05")),
            row("doejane_12345", 3.0, LmsId("canvas", "12345"))]


def test_blackboard_file_from_scratch_makes_a_column_read_by_username(tmp_path):
    done = lms.export(blackboard_rows(), "blackboard", tmp_path, column="Lab 3")
    assert blackboard_upload(done.path.read_bytes(), ",") == {("kwu", "new: Lab 3"): "40"}
    assert read_csv(done.path.read_bytes())[0] == ["Username", "Lab 3"]
    assert done.unmatched == ("doejane_12345 (no Blackboard id: graded from a canvas download)",)


@pytest.mark.parametrize("form", ["csv", "xls"])
def test_blackboard_download_round_trips_into_its_own_column(form, tmp_path):
    sheet = tmp_path / f"gc_download.{form}"
    if form == "csv":
        sheet.write_text(BLACKBOARD_EXPORT)
    else:  # the .xls Blackboard offers by default: tab-delimited UTF-16 with a BOM, no quotes
        tabbed = "\r\n".join("\t".join(next(csv.reader([line]))) for line in BLACKBOARD_EXPORT.splitlines()) + "\r\n"
        sheet.write_bytes(tabbed.encode("utf-16"))
    delimiter = "," if form == "csv" else "\t"
    done = lms.export(blackboard_rows(), "blackboard", tmp_path, column="Lab 3", sheet=sheet)
    data = done.path.read_bytes()
    assert data.startswith(b"\xff\xfe") == (form == "xls")
    assert blackboard_upload(data, delimiter) == {("kwu", "id 123456"): "40"}  # the existing column, by its id
    assert done.not_graded == ("lng",)
    old, new = read_csv(sheet.read_bytes(), delimiter), read_csv(data, delimiter)
    assert [r[:6] + r[7:] for r in old] == [r[:6] + r[7:] for r in new]


def test_a_sheet_no_lms_would_read_is_refused_with_what_to_export(tmp_path):
    (tmp_path / "x.csv").write_text("name,score\nann,3\n")
    with pytest.raises(InputError, match="not a Canvas gradebook export"):
        lms.export(canvas_rows(), "canvas", tmp_path, column="Lab 3", sheet=tmp_path / "x.csv")
    with pytest.raises(InputError, match="Username column"):
        lms.export(blackboard_rows(), "blackboard", tmp_path, column="Lab 3", sheet=tmp_path / "x.csv")
    two = tmp_path / "two.csv"
    two.write_text("Student,ID,SIS User ID,SIS Login ID,Section,Lab 3 (1),Lab 3 (2)\n")
    with pytest.raises(InputError, match="2 columns for 'Lab 3'"):
        lms.export(canvas_rows(), "canvas", tmp_path, column="Lab 3", sheet=two)


@pytest.mark.subprocess
def test_report_writes_the_lms_file_and_says_who_is_left_out(tmp_path):
    from shadergrade.report.json_report import batch_row_to_dict

    jsonl = tmp_path / "results.jsonl"
    jsonl.write_text("".join(json.dumps(batch_row_to_dict(r)) + "\n" for r in moodle_rows()))
    sheet = tmp_path / "worksheet.csv"
    sheet.write_text(MOODLE_EXPORT)
    proc = cli("report", str(jsonl), "--out", str(tmp_path / "out"), "--lms", "moodle", "--lms-sheet", str(sheet),
               cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "moodle: " in proc.stdout and "(2 grades, filled into worksheet.csv)" in proc.stdout
    assert "not in the moodle file: kwu (no Moodle id: graded from a blackboard download)" in proc.stdout
    assert "1 students of worksheet.csv have no submission here" in proc.stdout
    assert moodle_import((tmp_path / "out" / lms.FILES["moodle"]).read_bytes())["Bo Chen"][0] == "12.5"
    refused = cli("report", str(jsonl), "--out", str(tmp_path / "out2"), "--lms", "canvas", "--lms-sheet", str(sheet),
                  cwd=tmp_path)
    assert refused.returncode == 2 and "not a Canvas gradebook export" in refused.stderr
