"""How alike a class's shaders are, for the instructor to look at: submissions that are the same
code, or nearly, once comments, spacing, number formatting and the names chosen are set aside;
and submissions that are (near) copies of the reference shaders or of the untouched template.

Flags only: a grade never changes, and near-alike code is common in an assignment where the
lecture gives the formula, so the thresholds are high and every flag says how alike.

A shader becomes a token sequence: comments and preprocessor lines dropped, GLSL's own words
(keywords, types, built-in functions and variables) kept, every other name replaced by its
order of first appearance in the submission (both files, so a varying keeps its number), and
numbers written one way (1., 1.0, 1.00 are 1.0). Two submissions' likeness is the Jaccard index
of their sets of 5-token runs: 1.0 for the same code renamed, falling as statements change.

`fingerprint` is kept per student in the report folder (similarity.json), so `report` and
`merge` compare a whole class, across shards, without the submissions.
"""

from __future__ import annotations

import itertools
import json
import math
import re
from array import array
from collections.abc import Collection, Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, overload

import numpy as np

from ..glsl import ShaderSource

if TYPE_CHECKING:
    from ..assignment import Assignment

SCHEMA = "shadergrade.similarity/1"
SAME = 0.9  # two students: flagged from here
LIKE_REFERENCE = 0.9
LIKE_TEMPLATE = 0.97  # a finished shader still shares most of the template's lines
RUN = 5

_TOKEN = re.compile(r"[A-Za-z_]\w*|\d+\.\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?[uU]?|"
                    r"[-+*/%<>=!&|^]=?|&&|\|\||\+\+|--|[()\[\]{};,.?:~]")
_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
_GLSL = frozenset("""
attribute const uniform varying buffer shared coherent volatile restrict readonly writeonly layout centroid flat
smooth noperspective patch sample break continue do for while switch case default if else subroutine in out inout
float double int void bool true false invariant precise discard return mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2
mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 uint uvec2 uvec3 uvec4 dvec2
dvec3 dvec4 lowp mediump highp precision sampler1D sampler2D sampler3D samplerCube sampler2DShadow struct
radians degrees sin cos tan asin acos atan pow exp log exp2 log2 sqrt inversesqrt abs sign floor trunc round ceil
fract mod min max clamp mix step smoothstep length distance dot cross normalize faceforward reflect refract
matrixCompMult transpose inverse determinant outerProduct texture texture2D textureCube lessThan greaterThan equal
notEqual any all not gl_Position gl_FragColor gl_FragCoord gl_FrontFacing gl_PointSize gl_FragData
""".split())


def tokens(*sources: str) -> list[str]:
    names: dict[str, str] = {}
    out: list[str] = []
    for i, text in enumerate(sources):
        if i:
            out.append("|")
        text = _COMMENT.sub(" ", text)
        text = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("#"))
        for t in _TOKEN.findall(text):
            if t[0].isalpha() or t[0] == "_":
                if t not in _GLSL and not t.startswith("gl_"):
                    t = names.setdefault(t, f"${len(names)}")
            elif t[0].isdigit() or t[0] == ".":
                if any(c in t for c in ".eE") and not t.lower().startswith("0x"):
                    try:
                        t = repr(float(t))
                    except ValueError:
                        pass
            out.append(t)
    return out


def fingerprint(vertex: ShaderSource | None, fragment: ShaderSource | None) -> str:
    """What is kept of a submission to compare it: its normalised tokens, space-separated."""
    return " ".join(tokens(vertex.text if vertex else "", fragment.text if fragment else ""))


def _runs(fp: str) -> frozenset[tuple[str, ...]]:
    t = fp.split()
    return frozenset(tuple(t[i:i + RUN]) for i in range(max(len(t) - RUN + 1, 1)))


def likeness(a: str, b: str) -> float:
    ra, rb = _runs(a), _runs(b)
    return len(ra & rb) / len(ra | rb) if ra or rb else 0.0


@dataclass(frozen=True)
class Flag:
    students: tuple[str, ...]  # two students, or one and what it copies
    what: str  # "alike", "reference", "template"
    likeness: float


_WHAT = ("alike", "reference", "template")


@dataclass(frozen=True, eq=False)
class Flags(Sequence[Flag]):
    """A class's flags, the most alike first, each made when it is read: a class of copies has
    tens of thousands (every pair of copies is one), held here as four numbers each."""

    students: tuple[str, ...]  # by name: a flag names them by their place here
    first: np.ndarray  # (n,) the first student's place
    second: np.ndarray  # (n,) the second's, -1 for a flag of one student
    what: np.ndarray  # (n,) its place in _WHAT
    likeness: np.ndarray  # (n,) 3 digits

    def __len__(self) -> int:
        return len(self.first)

    @overload
    def __getitem__(self, k: int) -> Flag: ...

    @overload
    def __getitem__(self, k: slice) -> list[Flag]: ...

    def __getitem__(self, k: int | slice) -> Flag | list[Flag]:
        if isinstance(k, slice):
            return [self[i] for i in range(*k.indices(len(self)))]
        a, b = int(self.first[k]), int(self.second[k])
        who = (self.students[a], self.students[b]) if b >= 0 else (self.students[a],)
        return Flag(who, _WHAT[int(self.what[k])], float(self.likeness[k]))


def _alike(runs: Mapping[str, Collection[Hashable]], threshold: float) -> list[tuple[str, str, float]]:
    """Every pair (a, b), a < b, at least `threshold` alike, with its likeness, the most alike first."""
    students, first, second, j = _alike_numbered({s: _numbered(rs) for s, rs in runs.items()}, threshold)
    return [(students[a], students[b], x) for a, b, x in zip(first.tolist(), second.tolist(), j.tolist(), strict=True)]


def _numbered(runs: Iterable[Hashable]) -> np.ndarray:
    """A set of runs as the sorted numbers of its runs: each run's hash, the same for the same run
    throughout a process. Sets of numbers intersect as the runs do, so every likeness is the same
    to the bit unless two of a class's different runs share a 64-bit hash (for 10^6 runs, a chance
    of about 3 in 10^8); and a class's runs are held as 8 bytes each, never as the runs (a class of
    500 held 35 MB of them as tuples, 9 MB as sets of numbers)."""
    return np.unique(np.fromiter((hash(r) for r in runs), np.int64))


def _common(a: np.ndarray, b: np.ndarray) -> int:
    """How many numbers two sorted arrays of distinct numbers share."""
    if not len(a) or not len(b):
        return 0
    at = np.searchsorted(b, a)
    at[at == len(b)] = len(b) - 1
    return int(np.count_nonzero(b[at] == a))


def _jaccard(a: np.ndarray, b: np.ndarray) -> float:
    both = _common(a, b)
    return both / (len(a) + len(b) - both)  # |A u B| = |A| + |B| - |A n B|: the same number as counting it


def _alike_numbered(runs: dict[str, np.ndarray], threshold: float
                    ) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray]:
    """`_alike` of sets already numbered (`_numbered`): the students by name, and for each pair the
    places of its two students among them and its likeness, as arrays.

    Comparing every pair is quadratic: 4.6 s for a class of 500, in every report. Prefix filtering
    (Chaudhuri, Ganti & Kaushik, ICDE 2006; Bayardo, Ma & Srikant, WWW 2007) finds the same
    pairs: order every set's runs by how few students share them, rarest first. Two sets with
    J >= t share at least ceil(t |R|) runs, so the rarest run they share lies among the first
    |R| - ceil(t |R|) + 1 of R's (and of S's, alike): a pair that shares none of those cannot
    be flagged. Students write their own code in the rarest runs, so few pairs are left to count.
    """
    students = sorted(runs)
    n = len(students)
    if not n:
        return [], np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    values, shared = np.unique(np.concatenate([runs[s] for s in students]), return_counts=True)
    rank = np.empty(len(values), np.int64)
    rank[np.lexsort((values, shared))] = np.arange(len(values))  # rarest first; any one order finds the same pairs
    ordered = [np.sort(rank[np.searchsorted(values, runs[s])]) for s in students]
    del values, shared, rank
    bar = threshold - 1e-9  # a float's t |R| may land a hair above the integer: err on the longer prefix
    seen: dict[int, list[int]] = {}  # a prefix run -> the students so far whose prefix holds it
    found_first, found_second, found_j = array("q"), array("q"), array("d")
    for k, o in enumerate(ordered):
        partners: set[int] = set()  # the earlier students k shares a prefix run with: its candidate pairs
        for r in o[:len(o) - math.ceil(bar * len(o)) + 1].tolist():
            earlier = seen.setdefault(r, [])
            partners.update(earlier)
            earlier.append(k)
        for i in partners:
            la, lb = len(ordered[i]), len(o)
            if min(la, lb) < bar * max(la, lb):  # J <= |small| / |large| < t
                continue
            x = _jaccard(ordered[i], o)
            if x >= threshold:
                found_first.append(i)
                found_second.append(k)
                found_j.append(x)
    del seen
    first, second = np.frombuffer(found_first, np.int64), np.frombuffer(found_second, np.int64)
    j = np.frombuffer(found_j, np.float64)
    order = np.lexsort((second, first, -j))  # the most alike first, then by the students' names
    return students, first[order], second[order], j[order]


def flags(fingerprints: dict[str, str], *, reference: Iterable[str] = (), template: str = "") -> Flags:
    """Every pair of students at least SAME alike, and every student at least LIKE_REFERENCE alike
    to one of the reference's fingerprints (its variants) or LIKE_TEMPLATE to the template's; the
    most alike first. Empty fingerprints (nothing readable) are never flagged."""
    runs = {s: _numbered(_runs(fp)) for s, fp in fingerprints.items() if fp.strip(" |")}
    students, first, second, j = _alike_numbered(runs, SAME)
    refs = [_numbered(_runs(r)) for r in reference]
    tmpl = _numbered(_runs(template)) if template else None
    ones: list[tuple[int, int, float]] = []  # (the student's place, what, likeness)
    for i, s in enumerate(students):
        rs = runs[s]
        best = max((_jaccard(rs, r) for r in refs), default=0.0)
        if best >= LIKE_REFERENCE:
            ones.append((i, 1, best))
        if tmpl is not None and (same := _jaccard(rs, tmpl)) >= LIKE_TEMPLATE:
            ones.append((i, 2, same))
    first = np.concatenate([first, np.array([o[0] for o in ones], np.int64)])
    second = np.concatenate([second, np.full(len(ones), -1, np.int64)])  # (a,) before (a, b), as tuples sort
    what = np.concatenate([np.zeros(len(j), np.int8), np.array([o[1] for o in ones], np.int8)])
    # each likeness as the page says it, 3 digits by Python's rounding (numpy's may differ in the
    # last place), and the flags sorted by that
    likeness = np.fromiter((round(float(x), 3) for x in itertools.chain(j, (o[2] for o in ones))), np.float64,
                           len(first))
    order = np.lexsort((second, first, -likeness))  # stable: a student's reference flag before its template one
    return Flags(tuple(students), first[order], second[order], what[order], likeness[order])


def write(path: Path, students: dict[str, str], *, reference: list[str], template: str) -> None:
    path.write_text(json.dumps({"schema": SCHEMA, "reference": reference, "template": template,
                                "students": dict(sorted(students.items()))}), encoding="utf-8")


def read(path: Path) -> tuple[dict[str, str], list[str], str]:
    """(students' fingerprints, the reference's, the template's); nothing when the file is
    missing or is not one of ours (it is only ever compared, never run)."""
    try:
        d = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}, [], ""
    if not (isinstance(d, dict) and d.get("schema") == SCHEMA and isinstance(d.get("students"), dict)):
        return {}, [], ""
    students = {k: v for k, v in d["students"].items() if isinstance(k, str) and isinstance(v, str)}
    reference = [r for r in d.get("reference") or [] if isinstance(r, str)]
    template = d["template"] if isinstance(d.get("template"), str) else ""
    return students, reference, template


def class_prints(entries: Iterable[tuple[str, Path | None]], assignment: Assignment
                 ) -> tuple[dict[str, str], list[str], str]:
    """Every student of a batch fingerprinted (their shaders, read as grading reads them), the
    assignment's reference (each accepted variant) and the template: (the students', the
    reference's, the template's), for similarity.json."""
    from ..reference import Model, reference_sources, variants
    from ..resources import data_dir
    from ..submission import load_submission

    students = {}
    for student, folder in entries:
        if folder is None:
            continue
        try:
            sub = load_submission(folder, assignment.spec.files)
        except Exception:  # unreadable: the grade says why; nothing to compare
            continue
        students[student] = fingerprint(sub.vertex, sub.fragment)
    spec = assignment.spec
    reference = [fingerprint(*reference_sources(Model.of(spec), v)) for v in variants(spec)]
    template = ""
    own = assignment.folder / "template"  # a textbook assignment's starting point, else the lecture's
    try:
        t = load_submission(own if own.is_dir() else data_dir("student_template"), spec.files)
        template = fingerprint(t.vertex, t.fragment)
    except Exception:  # not shipped here
        pass
    return students, reference, template
