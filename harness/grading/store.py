"""Reference frames by one key: in memory, on disk (cache/frames.py), or still being rendered.

A batch worker's store lives for the whole class, so each scene, variant, term and known
mistake is rendered once. Memory holds up to `max_bytes` of frames (the least recently used of
those not used lately are dropped, and come back from disk when needed again: `keep`); every
frame rendered is written to disk.
The store renders nothing: the Session asks it which keys are `missing`, renders those, and
tells it what is on its way (`expect`).
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from .. import limits
from ..cache import frames as refcache
from ..frame import Frame, is_shared
from ..reference import Model, Variant

if TYPE_CHECKING:
    from ..assignment import Assignment
    from ..diagnosis.catalogue import Mistake
    from ..gl.seam import Rendered
    from ..scene import SceneSpec


@dataclass(frozen=True)
class RefKey:
    """One reference render: which program (model, variant, known mistake) on which scene and pass."""

    model: Model
    variant: Variant
    mistake: str | None  # a known mistake's id; None for the reference itself
    scene: str = ""  # the scene's render_key: everything that changes its pixels ("" for a program)
    base_dir: str = ""  # what the scene's mesh file is relative to
    term: str | None = None  # the term render's term; None for the full render
    overrides: str = ""  # a digest of the uniform values a fitting candidate replaces ("" for none)
    # a term render's held roles (Assignment.held_roles): term checks leave them on, so two set-ups
    # holding different values on one scene draw different term renders
    held: str = ""
    _hash: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # worked out once: a grade looks keys up over a thousand times, and each hash of the
        # fields would hash the model and the variant again
        object.__setattr__(self, "_hash", hash((self.model, self.variant, self.mistake, self.scene, self.base_dir,
                                                self.term, self.overrides, self.held)))

    def __hash__(self) -> int:
        return self._hash

    @classmethod
    def of(cls, assignment: Assignment, variant: Variant, mistake: Mistake | None = None,
           scene: SceneSpec | None = None, term: str | None = None) -> RefKey:
        spec = assignment.spec
        held = ",".join(sorted(assignment.held_roles)) if term is not None else ""
        return cls(Model.of(spec), variant, mistake.id if mistake else None,
                   scene.render_key if scene else "", str(scene.base_dir) if scene else "", term, held=held)

    @property
    def program(self) -> RefKey:
        """The key of the program alone (what the GL side compiles once)."""
        return replace(self, scene="", base_dir="", term=None, overrides="", held="")

    @property
    def render(self) -> RefKey:
        """The key shared by a program's renders of one scene (full, terms, fitted values): what
        the disk key is made from."""
        return replace(self, term=None, overrides="", held="")


LIVE = 8  # a frame held is used lately when used in the last LIVE x (frames held) keeps and uses
MAX_ASIDE = 64  # frames held aside (keep): more than one scene's mistake or fitting frames at once
_ONE_LIGHT_COLOUR = "lightSpecular"  # what most set-ups hold: their disk keys stay as they were


def footprint(frame: Frame) -> int:
    """The bytes of the arrays a frame holds now: its planes (or the crop of them it was loaded
    with) and masks (and the float colours of a frame drawn in this process), and the masks worked
    out from them so far (edge, brightest, valid). The NaN mask all frames without NaN share
    counts nothing; `valid` that is `covered` counts once."""
    return sum(a.nbytes for a in frame.arrays() if not is_shared(a))


@dataclass
class ReferenceStore:
    max_bytes: int = limits.MAX_FRAME_BYTES
    frames: OrderedDict[RefKey, Frame] = field(default_factory=OrderedDict)  # least recently used first
    pending: dict[RefKey, tuple[Rendered, int]] = field(default_factory=dict)  # a ticket and the pass's index
    nbytes: int = 0  # of the frames, as counted when each was kept (or since recounted)
    _sizes: dict[RefKey, tuple[int, int]] = field(default_factory=dict)  # footprint, at Frame.derived_version
    _disk_bases: dict[RefKey, str] = field(default_factory=dict)  # by RefKey.render
    _uncounted: int = 0  # frames kept since the sizes were last counted again
    _tick: int = 0  # counts the frames kept and the uses of frames held
    _used: dict[RefKey, int] = field(default_factory=dict)  # the tick of each held frame's last use
    _aside: OrderedDict[RefKey, Frame] = field(default_factory=OrderedDict)  # keep's: the last, not held

    def missing(self, keys: Iterable[RefKey], *, generation: int, disk_base: Callable[[], str]) -> list[RefKey]:
        """The keys that neither memory, disk nor a render on its way holds. What disk holds is
        loaded. `disk_base()` describes the keys' render for the disk cache (the sources, mesh
        file and renderer); it is asked once per render. A render asked of a render server that
        has since been replaced (another `generation`) is forgotten."""
        todo = []
        for key in keys:
            waiting = self.pending.get(key)
            if waiting is not None and getattr(waiting[0], "generation", generation) != generation:
                del self.pending[key]
            if self.holds(key):
                continue
            cached = refcache.load(self.disk_key(key, disk_base))
            if cached is not None:
                self.keep(key, cached)
            else:
                todo.append(key)
        return todo

    def holds(self, key: RefKey) -> bool:
        """Whether memory holds the key's frame, or a render of it is on its way."""
        return key in self.frames or key in self._aside or key in self.pending

    def expect(self, keys: list[RefKey], ticket: Rendered, places: list[int] | None = None) -> None:
        """`ticket` renders `keys`' frames, in this order (or at these `places` of its passes)."""
        for key, i in zip(keys, places if places is not None else range(len(keys)), strict=True):
            self.pending[key] = (ticket, i)

    def get(self, key: RefKey) -> Frame | None:
        """The frame, waiting for its render if it is on its way; None when neither memory nor a
        render holds it (dropped from memory since `missing`: ask again)."""
        frame = self.frames.get(key)
        if frame is not None:
            self.frames.move_to_end(key)  # recently used: the last to be dropped
            self._tick += 1
            self._used[key] = self._tick
            return frame
        frame = self._aside.get(key)
        if frame is not None:
            return frame
        waiting = self.pending.pop(key, None)
        if waiting is None:
            return None
        ticket, i = waiting
        frame = ticket.result()[i]
        refcache.store(self.disk_key(key), frame)
        self.keep(key, frame)
        return frame

    def keep(self, key: RefKey, frame: Frame) -> None:
        """Remember a frame within max_bytes. Room is made by dropping the least recently used of
        the frames no grade has used lately (in the last LIVE x as many uses as frames held). When
        every frame held was used lately, the new one is only held aside, among the last MAX_ASIDE
        such, for the `get`s that follow. The store may be smaller than what each grade reads (a
        failing student's mistake and fitting frames); dropping the least recently used would
        then drop, for each frame read, one that the next such grade reads first, and every
        failing student would read every frame from disk again (learnopengl-basic: 918 frames,
        0.18 s of CPU a failing student). This way the frames held stay held and only the rest
        is read again."""
        if key in self.frames or key in self._aside:
            return
        self._tick += 1
        size = footprint(frame)
        self._uncounted += 1
        # frames grow as their masks are worked out: count those again, but only once every
        # sixteenth of the frames held, or a store at its budget would look at every frame for
        # each one it keeps
        if self.nbytes + size > self.max_bytes and self._uncounted > len(self.frames) // 16:
            self._uncounted = 0
            for k, f in self.frames.items():
                counted, version = self._sizes[k]
                if version != f.derived_version:
                    self._sizes[k] = (now := footprint(f), f.derived_version)
                    self.nbytes += now - counted
        while self.nbytes > self.max_bytes and self.frames:  # grown past the budget: used lately or not
            self._drop_oldest()
        while self.nbytes + size > self.max_bytes and self.frames and \
                self._tick - self._used[next(iter(self.frames))] > LIVE * len(self.frames):
            self._drop_oldest()
        if self.nbytes + size > self.max_bytes and self.frames:
            self._aside[key] = frame
            if len(self._aside) > MAX_ASIDE:
                self._aside.popitem(last=False)
            return
        self.frames[key] = frame
        self._sizes[key] = (size, frame.derived_version)
        self._used[key] = self._tick
        self.nbytes += size

    def _drop_oldest(self) -> None:
        dropped, _ = self.frames.popitem(last=False)
        self.nbytes -= self._sizes.pop(dropped)[0]
        del self._used[dropped]

    def disk_key(self, key: RefKey, disk_base: Callable[[], str] | None = None) -> str:
        """The key's frame file in the disk cache (`disk_base` as for `missing`)."""
        base = self._disk_bases.get(key.render)
        if base is None:
            assert disk_base is not None, "a render is expected only after `missing` described it"
            base = self._disk_bases[key.render] = disk_base()
        held = f"-h{hashlib.sha256(key.held.encode()).hexdigest()[:12]}" if key.held not in ("", _ONE_LIGHT_COLOUR) \
            else ""
        return f"{base}-{key.term or 'full'}{held}" + (f"-{key.overrides}" if key.overrides else "")
