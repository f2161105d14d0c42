"""Read a student's submission folder: find the two shader files, decode them safely.

A submission is untrusted: anything wrong with it becomes a `SourceProblem` in the result, not an
exception. Only a path that is not there at all is a tool-level input error.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from . import webpage
from .errors import SubmissionError
from .glsl import ShaderSource, SourceProblem, decode_source, implied_es100, strip_comments
from .limits import MAX_FILES_SCANNED, MAX_NESTING, MAX_PAGE_BYTES, MAX_PAGES_READ, MAX_SOURCE_BYTES
from .safefile import NotRegular, read_regular, shown, special_kind
from .scene import FilesSpec

VERTEX_EXT = (".vert", ".vs", ".vsh", ".vert.glsl", ".vs.glsl")
FRAGMENT_EXT = (".frag", ".fs", ".fsh", ".frag.glsl", ".fs.glsl")


@dataclass(frozen=True)
class Submission:
    folder: str
    vertex: ShaderSource | None
    fragment: ShaderSource | None
    problems: tuple[SourceProblem, ...] = ()
    notes: tuple[str, ...] = ()  # how files were found, encodings fixed up

    @property
    def complete(self) -> bool:
        return self.vertex is not None and self.fragment is not None


def _looks_like(path: Path) -> str | None:
    try:
        text = strip_comments(read_regular(path, MAX_SOURCE_BYTES)[0].decode("utf-8", "replace"))
    except OSError:
        return None
    return webpage.code_stage(text)


def _find(files: list[Path], names: tuple[str, ...], exts: tuple[str, ...],
          stage: str) -> tuple[Path | None, str | None]:
    by_name = {f.name.lower(): f for f in files}
    for name in names:
        if name.lower() in by_name:
            return by_name[name.lower()], None
    by_ext = [f for f in files if f.name.lower().endswith(exts)]
    if len(by_ext) == 1:
        return by_ext[0], f"used {shown(by_ext[0].name)} as the {stage} shader (expected {' or '.join(names)})"
    if len(by_ext) > 1:
        return None, (f"several {stage} shaders ({', '.join(sorted(shown(f.name) for f in by_ext))}) and none "
                      f"named {' or '.join(names)}: rename the one to grade")
    by_content = [f for f in files if f.suffix.lower() in (".glsl", ".txt", ".shader") and _looks_like(f) == stage]
    if len(by_content) == 1:
        return by_content[0], f"used {shown(by_content[0].name)} as the {stage} shader (by its content)"
    return None, None




def _embedded(files: list[Path]) -> list[tuple[str, webpage.Embedded]]:
    """The shaders in the folder's web pages and scripts (WebGL hand-ins), with the file's shown name."""
    out = []
    pages = [f for f in files if f.name.lower().endswith(webpage.PAGE_EXT + webpage.SCRIPT_EXT)]
    for f in pages[:MAX_PAGES_READ]:
        try:
            data, _ = read_regular(f, MAX_PAGE_BYTES)
        except OSError:
            continue
        text = data.decode("utf-8", "replace").replace("\r\n", "\n").replace("\r", "\n")
        out += [(shown(f.name), e) for e in webpage.shaders_in(f.name, text)]
    return out


def load_submission(folder: Path, files: FilesSpec, _depth: int = 0) -> Submission:
    if not folder.exists():
        raise SubmissionError(f"{shown(str(folder))}: no such folder")
    if not folder.is_dir():
        raise SubmissionError(f"{shown(str(folder))} is a file; give the folder that holds your shaders")
    entries: list[Path] = []
    subfolders: list[Path] = []
    skipped: list[str] = []  # FIFOs, sockets, devices, links: never opened
    named: dict[str, str] = {}  # an expected name that is no regular file: what it is
    try:
        # the expected names first, looked up directly: whatever else the folder holds (a build
        # folder, thousands of images) cannot hide them
        for name in (*files.vertex, *files.fragment):
            p = folder / name
            try:
                kind = special_kind(p.lstat().st_mode)
            except (FileNotFoundError, NotADirectoryError):
                continue
            if kind is None:
                entries.append(p)
            else:
                named[name] = kind
                if kind != "a folder":
                    skipped.append(f"{shown(name)} ({kind})")
        listed = 0
        with os.scandir(folder) as it:  # the rest, bounded: never more than the cap is looked at
            for d in it:
                if listed >= MAX_FILES_SCANNED:
                    break
                listed += 1
                p = Path(d.path)
                if p in entries or d.name in named:
                    continue
                kind = special_kind(p.lstat().st_mode)
                if kind is None:
                    entries.append(p)
                elif kind == "a folder":
                    if not p.name.startswith((".", "__MACOSX")):
                        subfolders.append(p)
                else:
                    skipped.append(f"{shown(p.name)} ({kind})")
        entries.sort()
        subfolders.sort()
    except OSError as exc:
        raise SubmissionError(f"{shown(str(folder))}: cannot list it ({exc.strerror})") from None
    if not any(f.name.lower().endswith(VERTEX_EXT + FRAGMENT_EXT + webpage.PAGE_EXT + webpage.SCRIPT_EXT + (".glsl",))
               for f in entries) \
            and len(subfolders) == 1 and _depth < MAX_NESTING:
        # an upload of the folder itself (Gradescope, a zip made from the folder): look inside
        return load_submission(subfolders[0], files, _depth + 1)
    problems: list[SourceProblem] = []
    notes: list[str] = [f"skipped {', '.join(skipped)}: only regular files are read"] if skipped else []
    found: dict[str, ShaderSource | None] = {}
    embedded: list[tuple[str, webpage.Embedded]] | None = None  # read only when a stage has no file of its own
    for stage, names, exts in (("vertex", files.vertex, VERTEX_EXT), ("fragment", files.fragment, FRAGMENT_EXT)):
        path, note = _find(entries, names, exts, stage)
        found[stage] = None
        if path is None and note is None:  # a WebGL page or script that holds it?
            embedded = _embedded(entries) if embedded is None else embedded
            chosen, note = webpage.choose(embedded, stage, names)
            if chosen is not None:
                page, e = chosen
                decoded = decode_source(webpage.as_file_text(e).encode("utf-8"), file=page, stage=stage)
                if isinstance(decoded, SourceProblem):
                    problems.append(decoded)
                else:
                    found[stage] = decoded
                    notes += [note or "", *decoded.notes]
                continue
        if path is None:
            odd = next(((n, named[n]) for n in names if n in named), None)
            if odd is not None and note is None:  # the name is there, as no file one can read
                note = f"{shown(odd[0])} is {odd[1]}, not a file: the {stage} shader must be a plain file"
            problems.append(SourceProblem(
                names[0], None, note or f"no {stage} shader found: expected a file named {' or '.join(names)} "
                f"in {shown(folder.name or folder.resolve().name or str(folder))}/", "input"))  # `.`: its own name
            continue
        if note:
            notes.append(note)
        name = shown(path.name)
        try:
            data, size = read_regular(path, MAX_SOURCE_BYTES)
        except NotRegular as exc:
            problems.append(SourceProblem(name, None, f"cannot read {name}: {exc}", "input"))
            continue
        except OSError as exc:
            problems.append(SourceProblem(name, None, f"cannot read {name}: {exc.strerror}", "input"))
            continue
        # the cap holds whatever stat says: a file that grows (or a /proc file of size 0) is cut all the same
        decoded = decode_source(data, file=name, stage=stage, size=max(size, len(data)))
        if isinstance(decoded, SourceProblem):
            problems.append(decoded)
        else:
            found[stage] = decoded
            notes += decoded.notes
    vertex, fragment = found["vertex"], found["fragment"]
    if vertex is not None and fragment is not None:
        vertex, fragment, es = implied_es100(vertex, fragment)
        notes += [es] if es else []
    return Submission(shown(str(folder)), vertex, fragment, tuple(problems), tuple(notes))
