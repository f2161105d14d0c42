"""Find the students in a folder of submissions, in the layouts an LMS download comes in.

- a folder per student (`doe_jane/phong.vert`),
- a zip per student (`doe_jane.zip`), extracted safely into the work folder,
- the flat layout of a bulk download, one folder of files whose name prefix identifies the
  student (`doejane_12345_67890_phong.frag`, `doejane_LATE_12345_67890_phong.vert`).

Everything here is untrusted input: zip entries that escape the work folder, links, bombs and
oversized files are refused, and the refusal becomes that student's result.
"""

from __future__ import annotations

import re
import shutil
import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path

MAX_ZIP_BYTES = 20 * 1024 * 1024  # uncompressed, per student
MAX_ZIP_ENTRIES = 200
MAX_ENTRY_BYTES = 2 * 1024 * 1024
_FLAT = re.compile(r"^(?P<student>[A-Za-z0-9.-]+?)(?:_late)?_(?P<uid>\d+)_(?:\d+_)?(?P<file>.+)$", re.I)


@dataclass(frozen=True)
class Entry:
    student: str
    folder: Path | None  # the files to grade, or None when the submission could not be read
    problem: str = ""  # why not


def _safe_id(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)[:100].strip("._") or "student"


def extract_zip(archive: Path, target: Path) -> str:
    """Extract `archive` into `target`, refusing anything unsafe; '' or the reason it was refused."""
    try:
        with zipfile.ZipFile(archive) as z:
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
                    return f"the zip holds a link ({name}); submit the files themselves"
                parts = Path(name).parts
                if name.startswith(("/", "\\")) or ".." in parts or re.match(r"^[A-Za-z]:", name):
                    return f"the zip holds a path outside its folder ({name})"
                dest = (target / name).resolve()
                if root not in dest.parents and dest != root:
                    return f"the zip holds a path outside its folder ({name})"
                if info.is_dir():
                    dest.mkdir(parents=True, exist_ok=True)
                    continue
                if info.file_size > MAX_ENTRY_BYTES:
                    return f"{name} is {info.file_size / 2**20:.1f} MB; a shader is a few KB"
                dest.parent.mkdir(parents=True, exist_ok=True)
                with z.open(info) as src, dest.open("wb") as out:
                    # the declared size can lie: count what really comes out
                    copied = 0
                    while chunk := src.read(65536):
                        copied += len(chunk)
                        if copied > MAX_ENTRY_BYTES:
                            return f"{name} unpacks to more than {MAX_ENTRY_BYTES // 2**20} MB"
                        out.write(chunk)
    except (zipfile.BadZipFile, OSError, RuntimeError, NotImplementedError) as exc:
        return f"the zip cannot be read ({exc})"
    return ""


def discover(submissions: Path, work: Path) -> list[Entry]:
    """The students in `submissions`, sorted by id; zips and flat files staged under `work`."""
    entries: dict[str, Entry] = {}
    flat: dict[str, list[tuple[Path, str]]] = {}
    for path in sorted(submissions.iterdir()):
        if path.name.startswith(".") or path.is_symlink():
            continue
        if path.is_dir():
            entries[_safe_id(path.name)] = Entry(_safe_id(path.name), path)
        elif path.suffix.lower() == ".zip":
            sid = _safe_id(path.stem)
            target = work / "unzipped" / sid
            if target.exists():
                shutil.rmtree(target)
            problem = extract_zip(path, target)
            entries[sid] = Entry(sid, None if problem else target, problem)
        elif m := _FLAT.match(path.name):
            flat.setdefault(_safe_id(m.group("student").lower()), []).append((path, m.group("file")))
    for sid, files in flat.items():
        target = work / "flat" / sid
        target.mkdir(parents=True, exist_ok=True)
        for src, name in files:
            if src.stat().st_size <= MAX_ENTRY_BYTES:
                shutil.copy(src, target / _safe_id(name))
        if sid not in entries:
            entries[sid] = Entry(sid, target)
    return [entries[k] for k in sorted(entries)]
