"""Find the students in a folder of submissions, in the layouts an LMS download comes in.

- a folder per student (`doe_jane/phong.vert`),
- a zip per student (`doe_jane.zip`), extracted safely into the work folder,
- the flat layout of a bulk download, one folder of files whose name prefix identifies the
  student (`doejane_12345_67890_phong.frag`, `doejane_LATE_12345_67890_phong.vert`).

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
from ..safefile import read_regular, shown, special_kind

_FLAT = re.compile(r"^(?P<student>[A-Za-z0-9.-]+?)(?:_late)?_(?P<uid>\d+)_(?:\d+_)?(?P<file>.+)$", re.I)


@dataclass(frozen=True)
class Entry:
    student: str
    folder: Path | None  # the files to grade, or None when the submission could not be read
    problem: str = ""  # why not
    note: str = ""  # for the instructor: e.g. that the id was made unique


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

    flat: dict[str, list[tuple[Path, str]]] = {}
    for path in sorted(submissions.iterdir()):
        if path.name.startswith("."):
            continue
        kind = special_kind(path.lstat().st_mode)
        if kind == "a folder":
            sid, note = claim(path.name, f"the folder {shown(path.name)}")
            entries.append(Entry(sid, path, note=note))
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
        elif m := _FLAT.match(path.name):
            flat.setdefault(_safe_id(m.group("student").lower()), []).append((path, m.group("file")))
        else:
            skipped.append(shown(path.name))
    for student, files in flat.items():
        sid, note = claim(student, f"the files {shown(files[0][0].name)}, ...")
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
        entries.append(Entry(sid, target, note=note))
    return sorted(entries, key=lambda e: e.student), skipped
