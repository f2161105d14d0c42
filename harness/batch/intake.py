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

import hashlib
import os
import re
import shutil
import stat
import struct
import unicodedata
import zipfile
import zlib
from collections import Counter
from dataclasses import dataclass, replace
from pathlib import Path
from typing import BinaryIO

from ..errors import MachineError
from ..limits import MAX_ENTRY_BYTES, MAX_ZIP_BYTES, MAX_ZIP_ENTRIES
from ..results import LmsId
from ..safefile import read_regular, shown, special_kind

# Each LMS's own form of a name, anchored at both ends: what a student controls (their file's own
# name) comes last, so no form can be read out of it. Blackboard's assignment part is the
# shortest that fits (the first `_USER_attempt_DATE`); its receipts end in `.txt`.
_BLACKBOARD = re.compile(r"^(?P<assignment>.+?)_(?P<user>[^_]+)_attempt_(?P<when>\d{4}(?:-\d{2}){5})"
                         r"(?:_(?P<file>.+)|(?P<receipt>\.txt))?$")
_MOODLE = re.compile(r"^(?P<name>[^_]+)_(?P<uid>\d+)_assignsubmission_(?P<plugin>[a-z]+)_(?P<file>.*)$")
_CANVAS = re.compile(r"^(?P<student>[A-Za-z0-9.-]+?)(?P<late>_late)?_(?P<uid>\d+)_(?:(?P<sub>\d+)_)?(?P<file>.+)$",
                     re.I)
_LAYOUTS = (("blackboard", _BLACKBOARD), ("moodle", _MOODLE), ("canvas", _CANVAS))  # the tie's order


@dataclass(frozen=True)
class Entry:
    student: str  # an id derived from the source alone: the same on every run over the same folder
    folder: Path | None  # the files to grade, or None when the submission could not be read
    problem: str = ""  # why not
    note: str = ""  # for the instructor: e.g. that the id was made unique
    lms: LmsId | None = None  # who it is in the LMS the download came from
    source: str = ""  # what in the submissions folder it was made from (`doe_jane/`, `x.zip`, the flat files)


@dataclass
class _Flat:
    """One student's files of a flat download."""

    lms: LmsId
    files: list[tuple[Path, str]]  # (the file, its own name)
    attempts: dict[str, list[tuple[Path, str]]]  # Blackboard: by attempt time


@dataclass(frozen=True)
class _Named:
    """What a flat file's name says under one LMS's form."""

    key: str  # whose it is: the LMS's user id (Canvas, Moodle) or user name (Blackboard)
    base: str  # the readable part of the student's id
    lms: LmsId
    own: str  # the file's own name ('' for a receipt or online text: nothing to grade)
    attempt: str  # Blackboard's attempt time


def _named(layout: str, name: str) -> _Named | None:
    """A flat file's name read in `layout`'s form; None when it is not of that form."""
    if layout == "blackboard" and (m := _BLACKBOARD.match(name)):
        user = m.group("user")
        return _Named(user, user, LmsId("blackboard", user), m.group("file") or "", m.group("when"))
    if layout == "moodle" and (m := _MOODLE.match(name)):
        who, uid = m.group("name"), m.group("uid")
        own = m.group("file") if m.group("plugin") == "file" else ""
        return _Named(uid, f"{who}_{uid}", LmsId("moodle", uid, name=who), own, "")
    if layout == "canvas" and (m := _CANVAS.match(name)):
        uid, student = m.group("uid"), m.group("student")
        who = LmsId("canvas", uid, m.group("sub") or "", late=bool(m.group("late")), name=student)
        return _Named(uid, f"{student.lower()}_{uid}", who, m.group("file"), "")
    return None


def layouts_of(names: list[str]) -> dict[str, str]:
    """The LMS each flat file name is of. A name of one form only is of that form. A name several
    forms read (a Canvas file whose own name mimics Blackboard's `..._victim_attempt_DATE_x`) is
    of the form most of the download's unambiguous names have: a download is one LMS's, and a
    student's own file name is one among many. Ties go to the more specific form."""
    fits = {n: [layout for layout, pattern in _LAYOUTS if pattern.match(n)] for n in names}
    # Blackboard names every file of a download after the one assignment: a name whose assignment
    # part is another (`mallory_1001_5001` of a Canvas upload `jdoe_attempt_..._x`) is no Blackboard name
    parts = Counter(m.group("assignment") for n, f in fits.items() if f == ["blackboard"]
                    and (m := _BLACKBOARD.match(n)))
    if parts:
        common = parts.most_common(1)[0][0]
        for n, f in fits.items():
            m = _BLACKBOARD.match(n)
            if "blackboard" in f and m and m.group("assignment") != common:
                f.remove("blackboard")
    plain = [f[0] for f in fits.values() if len(f) == 1]
    counts = {layout: plain.count(layout) for layout, _ in _LAYOUTS}
    order = sorted((layout for layout, _ in _LAYOUTS), key=lambda layout: -counts[layout])  # stable: ties keep order
    return {n: next(layout for layout in order if layout in f) for n, f in fits.items() if f}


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
        named = data.get("assignment") if isinstance(data, dict) else None
        if isinstance(named, str):
            return named
    return None


_LETTERS = str.maketrans({"ß": "ss", "æ": "ae", "Æ": "AE", "œ": "oe", "Œ": "OE", "ø": "o", "Ø": "O", "ł": "l",
                          "Ł": "L", "đ": "d", "Đ": "D", "þ": "th", "Þ": "Th", "ı": "i"})


def _safe_id(name: str) -> str:
    """A name as an id of plain letters: accented letters as their base letter (`José Núñez` is
    `Jose_Nunez`, not `Jos__N__ez`), anything else that is no letter, digit, `.`, `_` or `-` as `_`."""
    plain = "".join(c for c in unicodedata.normalize("NFKD", name.translate(_LETTERS)) if not unicodedata.combining(c))
    return re.sub(r"[^A-Za-z0-9._-]", "_", plain)[:100].strip("._") or "student"


def _hashed(base: str, source: str) -> str:
    """`base` made unique by what it came from: the same source gives the same id on every run."""
    return f"{_safe_id(base)[:92]}-{hashlib.sha256(source.encode('utf-8', 'surrogateescape')).hexdigest()[:6]}"


def _unique(wanted: list[tuple[str, str, bool]]) -> list[tuple[str, str]]:
    """Ids for (readable base, source, named by an LMS id) triples, in order of precedence
    (folders, then zips, then an LMS's files). A student's id is the base, made safe, when that
    loses nothing of the name (or the LMS's user id in it makes it unique); else, or when an
    earlier source has the same id (compared without case: the report's student folders may
    live on a case-blind disk), the base with a hash of its own source. So an id comes from its
    source, never from a count of the others; and --resume keeps a line only when its source is
    the entry's (run.kept), so no late arrival can hand one student another's result. Each id
    comes with a note for the instructor when it is not the name itself."""
    ids: list[tuple[str, str]] = []
    taken: set[str] = set()
    for base, source, by_lms in wanted:
        sid = plain = _safe_id(base)
        why = ""
        if not by_lms and sid != base:
            sid, why = _hashed(base, source), "its name is not a plain id"
        salt = ""
        while sid.lower() in taken:  # a hashed id could meet a folder named like it: hash again, salted
            salt += "+"
            sid, why = _hashed(base, source + salt), f"the same id as another submission ({plain})"
        taken.add(sid.lower())
        ids.append((sid, f"{shown(source)}: {why}, graded as {sid}" if why else ""))
    return ids


_EOCD = b"PK\x05\x06"
_EOCD64_LOCATOR = b"PK\x06\x07"


def _central_directory(fh: BinaryIO) -> tuple[int, int] | None:
    """(entries, bytes) of a zip's central directory as its end record says, read from the last
    64 KB only; None when there is no end record (not a zip). Read before zipfile parses the
    directory, so a million-entry directory is refused for the cost of one read."""
    fh.seek(0, os.SEEK_END)
    size = fh.tell()
    tail_start = max(0, size - (65535 + 22 + 20))
    fh.seek(tail_start)
    tail = fh.read()
    at = tail.rfind(_EOCD)
    if at < 0 or len(tail) - at < 22:
        return None
    entries, cd_bytes = struct.unpack("<HI", tail[at + 10:at + 16])
    locator = tail.rfind(_EOCD64_LOCATOR, 0, at)
    if (entries == 0xFFFF or cd_bytes == 0xFFFFFFFF) and locator >= 0 and at - locator >= 20:
        (offset,) = struct.unpack("<Q", tail[locator + 8:locator + 16])
        fh.seek(offset)
        record = fh.read(56)
        if len(record) == 56 and record[:4] == b"PK\x06\x06":
            entries, cd_bytes = struct.unpack("<QQ", record[32:48])
    fh.seek(0)
    return entries, cd_bytes


def extract_zip(archive: Path, target: Path) -> tuple[str, list[str]]:
    """Extract `archive` into `target`, refusing anything unsafe: ('' or the reason it was refused,
    the special entries skipped). A write that fails (a full disk) is the machine's fault, not the
    zip's: MachineError."""
    skipped: list[str] = []
    try:
        fd = os.open(archive, os.O_RDONLY | os.O_NONBLOCK | os.O_NOFOLLOW)
    except OSError as exc:
        return f"the zip cannot be read ({exc.strerror})", skipped
    with os.fdopen(fd, "rb") as fh:
        kind = special_kind(os.fstat(fh.fileno()).st_mode)
        if kind:
            return f"{shown(archive.name)} is {kind}, not a zip file", skipped
        return _extract(fh, target, skipped, archive), skipped


def _extract(fh: BinaryIO, target: Path, skipped: list[str], archive: Path) -> str:
    try:
        directory = _central_directory(fh)
    except OSError as exc:
        return f"the zip cannot be read ({exc.strerror or 'a read error'})"
    if directory is None:
        return "the file is not a zip archive (it has no zip directory at its end)"
    entries, cd_bytes = directory
    if entries > MAX_ZIP_ENTRIES:
        return f"the zip holds {entries} entries (at most {MAX_ZIP_ENTRIES})"
    if cd_bytes > MAX_ZIP_ENTRIES * 1024:  # 200 entries with names of 1 KB each, at most
        return f"the zip's directory is {cd_bytes / 2**20:.1f} MB; a handful of shaders needs a few KB"
    try:
        with zipfile.ZipFile(fh) as z:
            infos = z.infolist()
            if len(infos) > MAX_ZIP_ENTRIES:
                return f"the zip holds {len(infos)} entries (at most {MAX_ZIP_ENTRIES})"
            total = sum(i.file_size for i in infos)
            if total > MAX_ZIP_BYTES:
                return f"the zip unpacks to {total / 2**20:.0f} MB (at most {MAX_ZIP_BYTES // 2**20} MB)"
            _make_folder(target, archive)
            root = target.resolve()
            for info in infos:
                refused = _entry(z, info, target, root, skipped, archive)
                if refused:
                    return refused
    except (zipfile.BadZipFile, OSError, RuntimeError, NotImplementedError, ValueError, EOFError,
            zlib.error) as exc:  # reading the zip: the zip's fault (a write's is MachineError, raised on)
        return f"the zip cannot be read ({_plain(exc)})"
    return ""


def _entry(z: zipfile.ZipFile, info: zipfile.ZipInfo, target: Path, root: Path, skipped: list[str],
           archive: Path) -> str:
    """Unpack one entry; '' or why the zip is refused."""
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
        _make_folder(dest, archive)
        return ""
    kind = special_kind(mode) if stat.S_IFMT(mode) else None  # no mode: a plain file
    if kind and kind != "a folder":  # a FIFO, device or socket entry: nothing to unpack
        skipped.append(f"{shown(name)} ({kind})")
        return ""
    if info.file_size > MAX_ENTRY_BYTES:
        return f"{shown(name)} is {info.file_size / 2**20:.1f} MB; a shader is a few KB"
    _make_folder(dest.parent, archive)
    with z.open(info) as src:
        try:
            out = dest.open("wb")
        except OSError as exc:
            raise _machine(exc, archive) from None
        with out:
            copied = 0  # the declared size can lie: count what really comes out
            while chunk := src.read(65536):
                copied += len(chunk)
                if copied > MAX_ENTRY_BYTES:
                    return f"{shown(name)} unpacks to more than {MAX_ENTRY_BYTES // 2**20} MB"
                try:
                    out.write(chunk)
                except OSError as exc:
                    raise _machine(exc, archive) from None
    return ""


def _make_folder(folder: Path, archive: Path) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _machine(exc, archive) from None


def _machine(exc: OSError, archive: Path) -> MachineError:
    """A write to the work folder failed (ENOSPC, EFBIG, EDQUOT, EACCES): the machine's fault."""
    return MachineError(f"cannot unpack {shown(archive.name)}: {exc.strerror or exc}",
                        hint="free some space (or fix the work folder's permissions) and run the same command "
                             "with --resume: no student is graded from a half-unpacked zip")


def _plain(exc: BaseException) -> str:
    """An error in words a TA can read: no absolute path of this machine, no Python repr."""
    text = getattr(exc, "strerror", None) or (str(exc.args[0]) if exc.args else type(exc).__name__)
    text = re.sub(r"(?:/[^\s'\"]+)+", "…", str(text))
    return shown(text.strip("'\"") or type(exc).__name__)


def discover(submissions: Path, work: Path) -> tuple[list[Entry], list[str]]:
    """The students in `submissions`, sorted by id (zips and flat files staged under `work`), and
    the names of what is none of the layouts and so not graded.

    Who a student is comes from the LMS's user id where the layout has one (two Canvas students
    named Jane Smith are two students), and each id from its source alone (`_unique`): the same
    folder gets the same id on every run, whatever else arrives later.
    """
    skipped: list[str] = []
    folders: list[tuple[Path, LmsId | None, str]] = []  # (path, who, readable base)
    zips: list[Path] = []
    flat_paths: list[Path] = []
    for path in sorted(submissions.iterdir()):
        if path.name.startswith("."):
            continue
        kind = special_kind(path.lstat().st_mode)
        if kind == "a folder":
            moodle = _MOODLE.match(path.name)
            if moodle and moodle.group("plugin") != "file":
                continue  # Moodle's online text of a student: no shader in it
            if moodle:
                uid, who = moodle.group("uid"), moodle.group("name")
                folders.append((path, LmsId("moodle", uid, name=who), f"{who}_{uid}"))
            else:
                folders.append((path, None, path.name))
        elif kind:  # a link could point anywhere on the grading machine; a FIFO would block a read
            skipped.append(f"{shown(path.name)} ({kind})")
        else:
            flat_paths.append(path)
    layouts = layouts_of([p.name for p in flat_paths])
    # a zip is an LMS's file only in an LMS's download (most of the flat files in its form): in a
    # class of zips per student, `jane_2024_lab3.zip` is Jane's zip, not Canvas user 2024's
    lms_download = 2 * len(layouts) > len(flat_paths)
    groups: dict[tuple[str, str], _Flat] = {}  # by (LMS, its user id): a name is no identity
    bases: dict[tuple[str, str], str] = {}
    for path in flat_paths:
        layout = layouts.get(path.name)
        if path.suffix.lower() == ".zip" and not lms_download:
            layout = None
        named = _named(layout, path.name) if layout else None
        if named is None:
            if path.suffix.lower() == ".zip":
                zips.append(path)  # a zip per student, named by the student
            else:
                skipped.append(shown(path.name))
            continue
        whose: tuple[str, str] = (named.lms.lms, named.key)
        group = groups.setdefault(whose, _Flat(named.lms, [], {}))
        bases.setdefault(whose, named.base)
        who = named.lms
        if who.lms == "canvas":  # one attachment id per file; LATE if any file was late
            attachments = group.lms.submission_id.split()
            if who.submission_id and who.submission_id not in attachments:
                attachments.append(who.submission_id)
            group.lms = LmsId("canvas", who.user_id, " ".join(attachments), group.lms.late or who.late, group.lms.name)
        if named.own:  # not a receipt, not online text
            (group.attempts.setdefault(named.attempt, []) if named.attempt else group.files).append((path, named.own))
    wanted = [(base, f"{p.name}/", who is not None) for p, who, base in folders]
    wanted += [(p.stem, p.name, False) for p in zips]
    flat_keys = list(groups)
    wanted += [(bases[k], f"{k[0]}:{k[1]}", True) for k in flat_keys]
    ids = _unique(wanted)
    entries: list[Entry] = []
    for (path, who, _), (sid, note) in zip(folders, ids, strict=False):
        entries.append(Entry(sid, path, note=note, lms=who, source=shown(f"{path.name}/")))
    for path, (sid, note) in zip(zips, ids[len(folders):], strict=False):
        target = work / "unzipped" / sid
        _fresh(target)
        problem, special = extract_zip(path, target)
        notes = [note, f"skipped in the zip: {', '.join(special)}" if special else ""]
        entries.append(Entry(sid, None if problem else target, problem, "; ".join(filter(None, notes)),
                             source=shown(path.name)))
    for whose, (sid, note) in zip(flat_keys, ids[len(folders) + len(zips):], strict=True):
        entry = _staged(groups[whose], sid, work / "flat" / sid, skipped)
        if entry is not None:
            entries.append(replace(entry, note="; ".join(filter(None, (note, entry.note)))))
    return sorted(entries, key=lambda e: e.student), skipped


def _fresh(target: Path) -> None:
    """An empty staging folder (one staged by an earlier run is emptied: no file of then is left)."""
    try:
        if target.exists():
            shutil.rmtree(target)
        target.mkdir(parents=True)
    except OSError as exc:
        raise MachineError(f"cannot prepare {target}: {exc.strerror or exc}",
                           hint="free some space (or fix the folder's permissions) and run the same command "
                                "with --resume") from None


def _staged(group: _Flat, sid: str, target: Path, skipped: list[str]) -> Entry | None:
    """One student's flat files, copied into `target` (a zip among them unpacked there)."""
    files, notes = group.files, []
    if group.attempts:  # Blackboard: the latest attempt is the one handed in
        latest = max(group.attempts)
        files = group.attempts[latest]
        group.lms = replace(group.lms, submission_id=latest)
        if len(group.attempts) > 1:
            notes.append(f"graded the latest of {len(group.attempts)} attempts ({latest})")
    if not files:  # only a receipt or online text: nothing handed in to grade
        skipped.append(f"{shown(sid)} (no file handed in)")
        return None
    _fresh(target)
    problem = ""
    for src, name in files:
        if name.lower().endswith(".zip"):
            problem, special = extract_zip(src, target / _safe_id(Path(name).stem))
            if special:
                notes.append(f"skipped in the zip: {', '.join(special)}")
            if problem:
                break
            continue
        try:
            data, _ = read_regular(src, MAX_ENTRY_BYTES)  # the cap while reading, whatever stat says
        except OSError:  # NotRegular included: a file swapped for a FIFO since it was listed
            notes.append(f"{shown(src.name)} could not be read as a regular file; left out")
            continue
        if len(data) > MAX_ENTRY_BYTES:
            notes.append(f"{shown(name)} is more than {MAX_ENTRY_BYTES // 2**20} MB (a shader is a few KB); left out")
            continue
        try:
            (target / _safe_id(name)).write_bytes(data)
        except OSError as exc:
            raise MachineError(f"cannot stage {shown(name)}: {exc.strerror or exc}",
                               hint="free some space and run the same command with --resume") from None
    source = "; ".join(sorted(src.name for src, _ in files))
    return Entry(sid, None if problem else target, problem, "; ".join(notes), lms=group.lms, source=shown(source))
