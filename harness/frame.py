"""What goes into a render (a Mesh, Textures, the DrawState) and what comes out (a Frame, and the
Sketch that bounds how well another frame can match it): plain data, no GL."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np


@dataclass(frozen=True, eq=False)
class Mesh:
    positions: np.ndarray  # (n, 4) float32, w = 1, three vertices per triangle
    normals: np.ndarray  # (n, 3) float32, unit length
    key: str = ""  # identifies the mesh across processes (GPU buffers are cached by it)
    uvs: np.ndarray | None = None  # (n, 2) float32 texture coordinates; None: all 0

    @property
    def triangles(self) -> int:
        return len(self.positions) // 3


@dataclass(frozen=True, eq=False)
class Texture:
    """RGBA8 pixels, row 0 at the bottom as GL reads them; `key` names it across processes."""

    key: str
    pixels: np.ndarray | None  # (h, w, 4) uint8; None once the renderer has it (a render request)

    @classmethod
    def solid(cls, rgba: tuple[int, int, int, int]) -> Texture:
        return cls("solid:" + ",".join(map(str, rgba)), np.array(rgba, np.uint8).reshape(1, 1, 4))

    def by_key(self) -> Texture:
        return Texture(self.key, None)


WHITE = Texture.solid((255, 255, 255, 255))  # what a sampler nothing binds gets


@dataclass(frozen=True)
class DrawState:
    """The framework's fixed-function state for a draw: culling, winding, bound textures, and the
    w its normal buffer gives a vec4 normal attribute."""

    cull: str = "none"  # none | back | front
    front_face: str = "ccw"  # ccw | cw
    textures: tuple[tuple[str, Texture], ...] = ()  # sampler name -> texture; others get WHITE
    normal_w: float = 1.0  # a vec4 normal attribute's w (GL gives 1 for three numbers)


Box = tuple[int, int, int, int]  # (top, bottom, left, right), end-exclusive
Window = tuple[Box, np.ndarray, np.ndarray]  # a box, the (3, ...) uint8 planes in it, the colour around it


@dataclass(eq=False)
class _Derived:
    """What a Frame has worked out from its arrays so far (or was made with): each None until
    known. Kept apart from the frame's three arrays so the frame stays immutable to its users and
    a reference frame, compared with every student of a batch, works each out once."""

    planes: np.ndarray | None = None
    window: Window | None = None  # the planes known in a box only (a frame from the cache), until `planes`
    box: Box | None = None
    box_known: bool = False  # box None means "nothing covered" only once this is True
    valid: np.ndarray | None = None
    brightest: np.ndarray | None = None
    edge: np.ndarray | None = None
    value_range: tuple[np.ndarray, np.ndarray] | None = None
    value_range_known: bool = False
    covered_count: int | None = None
    lights: dict[float, bool] = field(default_factory=dict)  # by tolerance
    changes: int = 0  # how many times a field was set: what holds memory may have grown since

    def __setattr__(self, name: str, value: object) -> None:
        object.__setattr__(self, name, value)
        if name != "changes":
            object.__setattr__(self, "changes", getattr(self, "changes", 0) + 1)


@dataclass(frozen=True, eq=False)
class Frame:
    """One render as grading sees it.

    It holds `covered` and `nonfinite`, and `rgb` when it was drawn in this process; everything
    else is derived from them, worked out when first asked for and kept (`_Derived`), or given by
    the constructor that knew it already. The invariants, whichever constructor made it:
    - `covered`, `nonfinite`: (h, w) bool; `nonfinite` is within `covered`; a frame without NaN
      holds the one read-only all-False mask frames of its size share (`is_shared`).
    - `planes`: (3, h, w) uint8, `rgb` as a UNORM8 window shows it (clamped, rounded); a frame
      known only in 8-bit units (the reference cache) has no `rgb`.
    - `box`: the rows and columns with covered pixels, None when none is; outside it every pixel
      holds one colour (the clear colour), which is what lets the cache keep the box alone.
    - `valid` is `covered & ~nonfinite` (the same array as `covered` when there is no NaN).
    - Nothing derived ever changes once known; the arrays are never written after construction.
    """

    rgb: np.ndarray | None  # (h, w, 3) float32 as the shader wrote it (not clamped), row 0 at the top
    covered: np.ndarray  # (h, w) bool: some fragment passed the depth test
    nonfinite: np.ndarray  # (h, w) bool: a covered pixel holding NaN or Inf
    _known: _Derived = field(default_factory=_Derived, repr=False)

    @property
    def planes(self) -> np.ndarray:
        """(3, h, w) uint8, as a UNORM8 window would show it (clamped, rounded).

        Channel-first so that per-channel work runs on contiguous memory. Unsigned: differences
        are taken as max - min (grading/compare.py), never a - b.
        """
        k = self._known
        if k.planes is None:
            if k.window is not None:  # a frame from the cache, whole only when asked for
                (top, bottom, left, right), crop, fill = k.window
                out = np.empty((3, *self.covered.shape), np.uint8)
                out[:] = fill[:, None, None]
                out[:, top:bottom, left:right] = crop
                k.window = None  # made whole, the crop (the file's bytes) is let go
                k.planes = out
            else:
                assert self.rgb is not None  # a frame from 8-bit planes has them from the start
                k.planes = np.ascontiguousarray(np.moveaxis(_unorm8(self.rgb), -1, 0))  # one plane after another
        return k.planes

    def planes_in(self, top: int, bottom: int, left: int, right: int) -> np.ndarray:
        """planes[:, top:bottom, left:right], read from the cached crop when it holds them (no
        whole frame made for a mistake's render that is only matched against)."""
        window = self._known.window
        if window is not None and self._known.planes is None:
            (t, b, lft, r), crop, _ = window
            if t <= top and bottom <= b and lft <= left and right <= r:
                out: np.ndarray = crop[:, top - t:bottom - t, left - lft:right - lft]
                return out
        return self.planes[:, top:bottom, left:right]

    @property
    def brightest(self) -> np.ndarray:
        """(h, w) the largest channel, 8-bit units."""
        k = self._known
        if k.brightest is None:
            p = self.planes
            k.brightest = np.maximum(np.maximum(p[0], p[1]), p[2])
        return k.brightest

    def lights(self, tolerance: float) -> bool:
        """Whether a covered pixel is brighter than `tolerance` (8-bit units): a term render that
        shows its term. Looked at in the box; remembered per tolerance, since a reference frame
        is asked for every student of a batch."""
        known = self._known.lights
        if tolerance not in known:
            top, bottom, left, right = self.box or (0, 0, 0, 0)
            inside = (slice(top, bottom), slice(left, right))
            known[tolerance] = bool((self.covered[inside] & (self.brightest[inside] > tolerance)).any())
        return known[tolerance]

    @property
    def value_range(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(lowest, highest) 8-bit value of each channel over the valid pixels; None if there are none."""
        k = self._known
        if not k.value_range_known:
            k.value_range, k.value_range_known = self._value_range(), True
        return k.value_range

    def _value_range(self) -> tuple[np.ndarray, np.ndarray] | None:
        if self.box is None:
            return None
        top, bottom, left, right = self.box
        valid = self.valid[top:bottom, left:right]
        if not valid.any():
            return None
        planes = self.planes[:, top:bottom, left:right]
        return (np.min(planes, axis=(1, 2), where=valid, initial=255),
                np.max(planes, axis=(1, 2), where=valid, initial=0))

    @property
    def box(self) -> Box | None:
        """(top, bottom, left, right), end-exclusive: the rows and columns with covered pixels."""
        k = self._known
        if not k.box_known:
            k.box, k.box_known = _covered_box(self.covered), True
        return k.box

    @property
    def covered_count(self) -> int:
        k = self._known
        if k.covered_count is None:
            k.covered_count = int(np.count_nonzero(self.covered))
        return k.covered_count

    @property
    def valid(self) -> np.ndarray:
        """(h, w) bool: covered and finite, the pixels that can match."""
        k = self._known
        if k.valid is None:
            k.valid = self.covered & ~self.nonfinite
        return k.valid

    @property
    def edge(self) -> np.ndarray:
        """(h, w) bool: pixels whose 3x3 neighbourhood is partly covered and partly not.

        Worked out only around the covered box (elsewhere every neighbourhood is empty), as two
        1-D passes. Kept: a reference frame is compared with every student of a batch.
        """
        k = self._known
        if k.edge is None:
            k.edge = self._edge()
        return k.edge

    def _edge(self) -> np.ndarray:
        h, w = self.covered.shape
        out = np.zeros((h, w), bool)
        if self.box is None:
            return out
        top, bottom, left, right = self.box
        top, bottom, left, right = max(0, top - 1), min(h, bottom + 1), max(0, left - 1), min(w, right + 1)
        # padded by repeating the border, so the image border is not a silhouette; pixel (y, x)
        # sits at (y + 1, x + 1) in the padded array
        c = np.pad(self.covered, 1, mode="edge")[top:bottom + 2, left:right + 2]
        rows_any, rows_all = c[:-2] | c[1:-1] | c[2:], c[:-2] & c[1:-1] & c[2:]
        any_ = rows_any[:, :-2] | rows_any[:, 1:-1] | rows_any[:, 2:]
        all_ = rows_all[:, :-2] & rows_all[:, 1:-1] & rows_all[:, 2:]
        out[top:bottom, left:right] = any_ & ~all_
        return out

    @property
    def derived_version(self) -> int:
        """Changes whenever the frame works out something more (what `arrays` holds may have grown)."""
        return self._known.changes

    def arrays(self) -> list[np.ndarray]:
        """Every array the frame holds now, given or worked out (the crop it was loaded with
        included), each once: what it costs in memory is theirs (grading/store.py)."""
        k = self._known
        held = [self.rgb, self.covered, self.nonfinite, k.planes, k.window[1] if k.window else None, k.valid,
                k.brightest, k.edge]
        out: list[np.ndarray] = []
        for a in held:
            if a is not None and all(a is not b for b in out):
                out.append(a)
        return out

    @classmethod
    def from_rgb(cls, rgb: np.ndarray, covered: np.ndarray) -> Frame:
        """A frame as the shader wrote it (`_nonfinite` says what counts as NaN)."""
        return cls._made(covered, _nonfinite(rgb, covered), _Derived(), rgb)

    @classmethod
    def drawn(cls, rgb: np.ndarray, covered: np.ndarray) -> Frame:
        """`from_rgb` for a frame GL drew on a cleared framebuffer, its planes made at once: every
        pixel outside the covered box holds the clear colour, so only the box is looked at for
        NaN (an uncovered pixel never counts as one) and converted; around it, the conversion of
        one such pixel. The same planes and masks, for less work (benchmarks/frames_identical.py
        --hashes gives the same hashes either way)."""
        h, w = covered.shape
        box = _covered_box(covered)
        top, bottom, left, right = box or (0, 0, 0, 0)
        inside = (slice(top, bottom), slice(left, right))
        planes = np.empty((3, h, w), np.uint8)
        if (bottom - top) * (right - left) < h * w:  # a pixel outside the box, holding the clear colour
            y, x = (0, 0) if top > 0 or left > 0 else (h - 1, w - 1)
            planes[:] = _unorm8(rgb[y, x])[:, None, None]
        nan = _nonfinite(rgb[inside], covered[inside])
        planes[:, top:bottom, left:right] = np.moveaxis(_unorm8(rgb[inside], finite=nan is None), -1, 0)
        nonfinite = None
        if nan is not None:
            nonfinite = np.zeros((h, w), bool)
            nonfinite[inside] = nan
        return cls._made(covered, nonfinite, _Derived(planes=planes, box=box, box_known=True), rgb)

    @classmethod
    def from_planes(cls, planes: np.ndarray, covered: np.ndarray, nonfinite: np.ndarray | None = None,
                    box: Box | None | Literal[False] = False) -> Frame:
        """A frame known only in 8-bit units (from the reference cache). nonfinite None: all
        finite (a shared read-only mask, and `valid` is `covered`). `box`, when the caller knows
        it (False: worked out when asked)."""
        known = _Derived(planes=planes)
        if box is not False:
            known.box, known.box_known = box, True
        return cls._made(covered, nonfinite, known)

    @classmethod
    def from_window(cls, covered: np.ndarray, nonfinite: np.ndarray | None, window: Box,
                    crop: np.ndarray, fill: np.ndarray, *, exact: bool) -> Frame:
        """A frame from the reference cache: its planes known in `window` only (`crop`, read-only,
        often a view of the file read), `fill` around it. The whole planes are made when first
        asked for (`planes_in` reads the crop). `exact`: the window is the covered box."""
        known = _Derived(window=(window, crop, fill))
        if exact:
            known.box = window if window[0] < window[1] and window[2] < window[3] else None
            known.box_known = True
        return cls._made(covered, nonfinite, known)

    @classmethod
    def _made(cls, covered: np.ndarray, nonfinite: np.ndarray | None, known: _Derived,
              rgb: np.ndarray | None = None) -> Frame:
        """A frame with what is `known` of it; nonfinite None: the NaN mask all frames without
        NaN share, and `valid` is `covered`."""
        if nonfinite is None:
            nonfinite, known.valid = _all_finite(covered.shape), covered
        return cls(rgb, covered, nonfinite, known)

    def to_u8(self) -> np.ndarray:
        """(h, w, 3) uint8 for pictures; NaN/Inf shown as magenta."""
        out = np.ascontiguousarray(np.moveaxis(self.planes, 0, -1))
        out[self.nonfinite] = (255, 0, 255)
        return out


SKETCH_BLOCK = 16  # pixels a side: a 256 x 256 frame's sketch is 16 x 16 blocks, about 2 KB


@dataclass(frozen=True, eq=False)
class Sketch:
    """What bounds a frame's exact match fraction from above without its pixels: for each block of
    SKETCH_BLOCK x SKETCH_BLOCK pixels on the image's grid, how many pixels it covers and each
    channel's lowest and highest value among them. Made only for a frame without NaN (a reference
    render): a student's pixel can match the frame's only where the frame covers its block and the
    student's tolerance band meets the block's range in every channel."""

    box: Box | None  # the frame's covered box
    covered_count: int
    origin: tuple[int, int]  # the first block's row and column, in blocks
    counts: np.ndarray  # (nby, nbx) uint16: covered pixels per block
    lo: np.ndarray  # (3, nby, nbx) uint8: per channel the lowest covered value (255 where none is covered)
    hi: np.ndarray  # (3, nby, nbx) uint8: the highest (0 where none is covered)

    @classmethod
    def of_nothing(cls) -> Sketch:
        """The sketch of a frame that covers nothing (no pixel of it matches)."""
        return cls(None, 0, (0, 0), np.zeros((0, 0), np.uint16), *(np.zeros((3, 0, 0), np.uint8),) * 2)

    @classmethod
    def of(cls, frame: Frame) -> Sketch | None:
        """The frame's sketch; None for a frame with NaN or Inf (always read whole)."""
        if not is_shared(frame.nonfinite):
            return None
        if frame.box is None:
            return cls.of_nothing()
        b, (top, bottom, left, right) = SKETCH_BLOCK, frame.box
        (by, bx), (ey, ex) = (top // b, left // b), (-(-bottom // b), -(-right // b))
        ny, nx = ey - by, ex - bx
        covered = np.zeros((ny * b, nx * b), bool)
        planes = np.zeros((3, ny * b, nx * b), np.uint8)
        inside = (slice(top - by * b, bottom - by * b), slice(left - bx * b, right - bx * b))
        covered[inside] = frame.covered[top:bottom, left:right]
        planes[(slice(None), *inside)] = frame.planes_in(top, bottom, left, right)
        return cls(frame.box, frame.covered_count, (by, bx), block_counts(covered).astype(np.uint16),
                   *block_range(planes, planes, covered))


def block_range(lo: np.ndarray, hi: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per block of SKETCH_BLOCK pixels a side and per channel, the lowest of `lo` and the highest
    of `hi` over the `mask` pixels (255 and 0 in a block with none): (3, h, w) u8 and (h, w) bool
    in, sides multiples of the block, (3, h / block, w / block) out. Rows first, then columns:
    each step reduces along contiguous memory, six times faster than both axes at once."""
    b, (_, h, w) = SKETCH_BLOCK, lo.shape
    off = (~mask).view(np.uint8) * np.uint8(255)
    low = np.maximum(lo, off).reshape(3, h // b, b, w).min(axis=2).reshape(3, h // b, w // b, b).min(axis=3)
    high = (hi * mask).reshape(3, h // b, b, w).max(axis=2).reshape(3, h // b, w // b, b).max(axis=3)
    return low, high


def block_counts(mask: np.ndarray) -> np.ndarray:
    """(h / block, w / block) int32: the `mask` pixels of each block."""
    b, (h, w) = SKETCH_BLOCK, mask.shape
    out: np.ndarray = mask.reshape(h // b, b, w).sum(axis=1, dtype=np.int32).reshape(h // b, w // b, b).sum(axis=2)
    return out


def _nonfinite(rgb: np.ndarray, covered: np.ndarray) -> np.ndarray | None:
    """(h, w) the covered pixels with NaN or Inf in a channel; None when there are none (one
    reduction tells, the usual case). Looked at per channel, since a sum would overflow two huge
    finite values to Inf, and +Inf + -Inf (undefined values a missing output reads) warns; the
    three are and-ed as planes: numpy's reduction over a trailing axis of 3 costs five times as
    much."""
    finite = np.isfinite(rgb)
    if finite.all():
        return None
    out: np.ndarray = covered & ~(finite[..., 0] & finite[..., 1] & finite[..., 2])
    return out


def _covered_box(covered: np.ndarray) -> Box | None:
    rows, cols = np.flatnonzero(covered.any(axis=1)), np.flatnonzero(covered.any(axis=0))
    if len(rows) == 0:
        return None
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def _unorm8(rgb: np.ndarray, *, finite: bool = False) -> np.ndarray:
    """(..., 3) uint8 of float colours as a UNORM8 window shows them: clamped, rounded to nearest.
    `finite`: the caller knows there is no NaN or Inf in `rgb`."""
    with np.errstate(over="ignore", invalid="ignore"):  # a shader's 1e38 becomes inf, then 255
        x = rgb * 255.0  # as read back, interleaved: rearranged once it is 8-bit (a quarter of the bytes)
        x += 0.5  # round to nearest, as GL converts to UNORM
        if finite:  # one pass, a third of fmax and fmin's two: the same bytes for every finite float32
            np.clip(x, 0.0, 255.0, out=x)  # (all 2**32 bit patterns compared: see the CHANGELOG)
        else:
            np.fmax(x, 0.0, out=x)  # fmax, not clip: NaN becomes 0 as well, in the same pass
            np.fmin(x, 255.0, out=x)
    out: np.ndarray = x.astype(np.uint8)
    return out


_SHARED: dict[tuple[int, ...], np.ndarray] = {}


def _all_finite(shape: tuple[int, ...]) -> np.ndarray:
    """No NaN anywhere, shared by the frames of one size: read-only, so no frame can change it."""
    out = _SHARED.get(shape)
    if out is None:
        out = _SHARED[shape] = np.zeros(shape, bool)
        out.setflags(write=False)
    return out


def is_shared(array: np.ndarray) -> bool:
    """Whether `array` is the NaN mask frames share (it costs no frame any memory)."""
    return _SHARED.get(array.shape) is array


TOLERANCE = 4.0  # 8-bit units per channel: the default of an assignment's `tolerance: abs:` too


@dataclass(frozen=True)
class Look:
    """A render that shows nothing of the lighting: no pixel drawn, or one colour everywhere."""

    kind: str  # "empty" (nothing covered) | "flat" (every covered pixel the same colour)
    colour: tuple[int, int, int]  # 8-bit; for "flat", the middle of the (narrow) range of colours


def flat_look(frame: Frame, *, tolerance: float = TOLERANCE) -> Look | None:
    """`Look` when the frame is empty or a single colour (within `tolerance`), else None."""
    if frame.box is None:
        return Look("empty", (0, 0, 0))
    span = frame.value_range  # cached: a reference frame is looked at for every student
    if span is None:
        return None  # all NaN: told as such elsewhere
    lo, hi = (x.astype(int) for x in span)
    if int((hi - lo).max()) > int(tolerance):
        return None
    mid = (lo + hi) // 2
    return Look("flat", (int(mid[0]), int(mid[1]), int(mid[2])))
