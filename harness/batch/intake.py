"""Find the students in a folder of submissions, in the layouts an LMS download comes in.

- a folder per student (`doe_jane/phong.vert`),
- a zip per student (`doe_jane.zip`), extracted safely into the work folder,
- the flat layouts of the LMS bulk downloads, one folder of files whose name prefix identifies
  the student, and Moodle's folder per student; who each one is in the LMS (its ids, Canvas's
  LATE mark) is kept for grades.csv:
  - Canvas: `doejane_12345_67890_phong.frag`, `doejane_LATE_12345_67890_phong.vert`
    (lastfirst, LATE, user id, attachment id, the file);
  - Moodle ("Download all submissions", mod/assign/locallib.php download_submissions): the full
    name (its underscores made spaces), the participant id and the plugin, as a folder
    `Jane Doe_1234567_assignsubmission_file_/phong.frag` or flat
    `Jane Doe_1234567_assignsubmission_file_phong.frag`; online text is not a shader;
  - Blackboard Learn (Grade Centre, "Assignment File Download"):
    `Lab 3_jdoe_attempt_2024-03-01-14-05-59_phong.frag` beside the attempt's receipt
    `Lab 3_jdoe_attempt_2024-03-01-14-05-59.txt`; of several attempts the latest is graded.

Everything here is untrusted input: zip entries that escape the work folder, links, bombs and
oversized files are refused, and the refusal becomes that student's result.
"""

from __future__ import annotations

import os
import re
import shutil
import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

from ..limits import MAX_ENTRY_BYTES, MAX_ZIP_BYTES, MAX_ZIP_ENTRIES
from ..results import LmsId
from ..safefile import read_regular, shown, special_kind

# most specific first: a Blackboard or Moodle name would also pass for Canvas's
_BLACKBOARD = re.compile(r"^(?P<assignment>.+)_(?P<user>[^_]+)_attempt_(?P<when>\d{4}(?:-\d{2}){5})(?:_(?P<file>.+))?$")
_MOODLE = re.compile(r"^(?P<name>[^_]+)_(?P<uid>\d+)_assignsubmission_(?P<plugin>[a-z]+)_(?P<file>.*)$")
_CANVAS = re.compile(r"^(?P<student>[A-Za-z0-9.-]+?)(?P<late>_late)?_(?P<uid>\d+)_(?:(?P<sub>\d+)_)?(?P<file>.+)$",
                     re.I)


@dataclass(frozen=True)
class Entry:
    student: str
    folder: Path | None  # the files to grade, or None when the submission could not be read
    problem: str = ""  # why not
    note: str = ""  # for the instructor: e.g. that the id was made unique
    lms: LmsId | None = None  # who it is in the LMS the download came from


@dataclass
class _Flat:
    """One student's files of a flat download."""

    lms: LmsId
    files: list[tuple[Path, str]]  # (the file, its own name)
    attempts: dict[str, list[tuple[Path, str]]]  # Blackboard: by attempt time


def _flat(path: Path) -> tuple[str, LmsId, str, str] | None:
    """(the student's id, who they are, the file's own name ('' for what is no file of theirs),
    Blackboard's attempt) of a file of a flat download; None for a file of none of them."""
    if m := _BLACKBOARD.match(path.name):
        user = m.group("user")
        return _safe_id(user), LmsId("blackboard", user), m.group("file") or "", m.group("when")
    if m := _MOODLE.match(path.name):
        name, uid = m.group("name"), m.group("uid")
        own = m.group("file") if m.group("plugin") == "file" else ""
        return _safe_id(f"{name}_{uid}"), LmsId("moodle", uid, name=name), own, ""
    if m := _CANVAS.match(path.name):
        who = LmsId("canvas", m.group("uid"), m.group("sub") or "", late=bool(m.group("late")),
                    name=m.group("student"))
        return _safe_id(m.group("student").lower()), who, m.group("file"), ""
    return None


def named_assignment(folder: Path) -> str | None:
    """The assignment a student's repository names in its shadergrade.yaml (at the top, or one
    folder down as an upload of the folder itself), read bounded; None when it names none."""
    from ..errors import HarnessError
    from ..yamlfile import read_yaml

    for config in (folder / "shadergrade.yaml", *sorted(folder.glob("*/shadergrade.yaml"))[:1]):
        try:
            if not stat.S_ISREG(config.lstat().st_mode):
                continue
            data, _ = read_yaml(config)
        except (OSError, HarnessError):
            continue
        if isinstance(data, dict) and isinstance(data.get("assignment"), str):
            return data["assignment"]
    return None


def _safe_id(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)[:100].strip("._") or "student"


def extract_zip(archive: Path, target: Path) -> tuple[str, list[str]]:
    """Extract `archive` into `target`, refusing anything unsafe: ('' or the reason it was refused,
    the special entries skipped)."""
    skipped: list[str] = []
    try:
        fd = os.open(archive, os.O_RDONLY | os.O_NONBLOCK | os.O_NOFOLLOW)
    except OSError as exc:
        return f"the zip cannot be read ({exc.strerror})", skipped
    with os.fdopen(fd, "rb") as fh:
        kind = special_kind(os.fstat(fh.fileno()).st_mode)
        if kind:
            return f"{shown(archive.name)} is {kind}, not a zip file", skipped
        return _extract(fh, target, skipped), skipped


def _extract(fh: BinaryIO, target: Path, skipped: list[str]) -> str:
    try:
        with zipfile.ZipFile(fh) as z:
            infos = z.infolist()
            if len(infos) > MAX_ZIP_ENTRIES:
                return f"the zip holds {len(infos)} entries (at most {MAX_ZIP_ENTRIES})"
            total = sum(i.file_size for i in infos)
            if total > MAX_ZIP_BYTES:
                return f"the zip unpacks to {total / 2**20:.0f} MB (at most {MAX_ZIP_BYTES // 2**20} MB)"
            target.mkdir(parents=True, exist_ok=True)
            root = target.resolve()
            for info in infos:
                name = info.filename
                mode = info.external_attr >> 16
                if stat.S_ISLNK(mode):
                    return f"the zip holds a link ({shown(name)}); submit the files themselves"
                parts = Path(name).parts
                if name.startswith(("/", "\\")) or ".." in parts or re.match(r"^[A-Za-z]:", name) or "\0" in name:
                    return f"the zip holds a path outside its folder ({shown(name)})"
                dest = (target / name).resolve()
                if root not in dest.parents and dest != root:
                    return f"the zip holds a path outside its folder ({shown(name)})"
                if info.is_dir():
                    dest.mkdir(parents=True, exist_ok=True)
                    continue
                kind = special_kind(mode) if stat.S_IFMT(mode) else None  # no mode: a plain file
                if kind and kind != "a folder":  # a FIFO, device or socket entry: nothing to unpack
                    skipped.append(f"{shown(name)} ({kind})")
                    continue
                if info.file_size > MAX_ENTRY_BYTES:
                    return f"{shown(name)} is {info.file_size / 2**20:.1f} MB; a shader is a few KB"
                dest.parent.mkdir(parents=True, exist_ok=True)
                with z.open(info) as src, dest.open("wb") as out:
                    # the declared size can lie: count what really comes out
                    copied = 0
                    while chunk := src.read(65536):
                        copied += len(chunk)
                        if copied > MAX_ENTRY_BYTES:
                            return f"{shown(name)} unpacks to more than {MAX_ENTRY_BYTES // 2**20} MB"
                        out.write(chunk)
    except (zipfile.BadZipFile, OSError, RuntimeError, NotImplementedError) as exc:
        return f"the zip cannot be read ({exc})"
    return ""


def discover(submissions: Path, work: Path) -> tuple[list[Entry], list[str]]:
    """The students in `submissions`, sorted by id (zips and flat files staged under `work`), and
    the names of what is none of the three layouts and so not graded.

    Two submissions that come to the same id (`doe_jane/` and `doe_jane.zip`, `Doe Jane/` and
    `doe_jane/`) are both graded: the later one, in name order, gets `-2`, `-3`, ... and a note.
    """
    entries: list[Entry] = []
    skipped: list[str] = []
    taken: set[str] = set()  # lower case: the report's student folders may live on a case-blind disk

    def claim(name: str, what: str) -> tuple[str, str]:
        sid = base = _safe_id(name)
        n = 1
        while sid.lower() in taken:
            n += 1
            sid = f"{base}-{n}"
        taken.add(sid.lower())
        return sid, (f"{what}: the same id as another submission ({base}), graded as {sid}" if n > 1 else "")

    flat: dict[str, _Flat] = {}
    for path in sorted(submissions.iterdir()):
        if path.name.startswith("."):
            continue
        kind = special_kind(path.lstat().st_mode)
        if kind == "a folder":
            moodle = _MOODLE.match(path.name)
            if moodle and moodle.group("plugin") != "file":
                continue  # Moodle's online text of a student: no shader in it
            name = f"{moodle.group('name')}_{moodle.group('uid')}" if moodle else path.name
            sid, note = claim(name, f"the folder {shown(path.name)}")
            who = LmsId("moodle", moodle.group("uid"), name=moodle.group("name")) if moodle else None
            entries.append(Entry(sid, path, note=note, lms=who))
        elif kind:  # a link could point anywhere on the grading machine; a FIFO would block a read
            skipped.append(f"{shown(path.name)} ({kind})")
        elif path.suffix.lower() == ".zip":
            sid, note = claim(path.stem, f"the zip {shown(path.name)}")
            target = work / "unzipped" / sid
            if target.exists():
                shutil.rmtree(target)
            problem, special = extract_zip(path, target)
            if special:
                note = "; ".join(filter(None, (note, f"skipped in the zip: {', '.join(special)}")))
            entries.append(Entry(sid, None if problem else target, problem, note))
        elif found := _flat(path):
            student, who, own, attempt = found
            group = flat.setdefault(student, _Flat(who, [], {}))
            if who.lms == "canvas" and who.submission_id and who.submission_id not in group.lms.submission_id.split():
                ids = " ".join(filter(None, (group.lms.submission_id, who.submission_id)))  # one per file
                group.lms = LmsId("canvas", who.user_id, ids, group.lms.late or who.late, who.name)
            if own:  # not a receipt, not online text
                (group.attempts.setdefault(attempt, []) if attempt else group.files).append((path, own))
        else:
            skipped.append(shown(path.name))
    for student, group in flat.items():
        files, note = group.files, ""
        if group.attempts:  # Blackboard: the latest attempt is the one handed in
            latest = max(group.attempts)
            files = group.attempts[latest]
            group.lms = LmsId("blackboard", group.lms.user_id, latest)
            if len(group.attempts) > 1:
                note = f"graded the latest of {len(group.attempts)} attempts ({latest})"
        if not files:  # only a receipt or online text: nothing handed in to grade
            skipped.append(f"{shown(student)} (no file handed in)")
            continue
        sid, same = claim(student, f"the files {shown(files[0][0].name)}, ...")
        note = "; ".join(filter(None, (same, note)))
        target = work / "flat" / sid
        if target.exists():  # staged by an earlier run: start again, so no file of then is left over
            shutil.rmtree(target)
        target.mkdir(parents=True)
        for src, name in files:
            try:
                data, _ = read_regular(src, MAX_ENTRY_BYTES)  # the cap while reading, whatever stat says
            except OSError:  # NotRegular included: a file swapped for a FIFO since it was listed
                continue
            if len(data) <= MAX_ENTRY_BYTES:
                (target / _safe_id(name)).write_bytes(data)
        entries.append(Entry(sid, target, note=note, lms=group.lms))
    return sorted(entries, key=lambda e: e.student), skipped
