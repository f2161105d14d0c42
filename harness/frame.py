"""What goes into a render (a Mesh) and what comes out (a Frame), as plain arrays: no GL."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass(frozen=True, eq=False)
class Mesh:
    positions: np.ndarray  # (n, 4) float32, w = 1, three vertices per triangle
    normals: np.ndarray  # (n, 3) float32, unit length
    key: str = ""  # identifies the mesh across processes (GPU buffers are cached by it)

    @property
    def triangles(self) -> int:
        return len(self.positions) // 3


@dataclass(frozen=True)
class Frame:
    rgb: np.ndarray | None  # (h, w, 3) float32 as the shader wrote it (not clamped), row 0 at the top;
    # None for a frame known only in 8-bit units (the reference cache)
    covered: np.ndarray  # (h, w) bool: some fragment passed the depth test
    nonfinite: np.ndarray  # (h, w) bool: a covered pixel holding NaN or Inf

    @cached_property
    def planes(self) -> np.ndarray:
        """(3, h, w) uint8, as a UNORM8 window would show it (clamped, rounded).

        Channel-first so that per-channel work runs on contiguous memory. Unsigned: differences
        are taken as max - min (compare.py), never a - b.
        """
        assert self.rgb is not None  # a frame from 8-bit planes has them cached from the start
        x = np.moveaxis(self.rgb, -1, 0) * 255.0 + 0.5  # round to nearest, as GL converts to UNORM
        np.clip(x, 0.0, 255.0, out=x)
        x[np.isnan(x)] = 0.0
        return x.astype(np.uint8)

    @cached_property
    def brightest(self) -> np.ndarray:
        """(h, w) the largest channel, 8-bit units."""
        p = self.planes
        return np.maximum(np.maximum(p[0], p[1]), p[2])

    @cached_property
    def box(self) -> tuple[int, int, int, int] | None:
        """(top, bottom, left, right), end-exclusive: the rows and columns with covered pixels."""
        rows, cols = np.flatnonzero(self.covered.any(axis=1)), np.flatnonzero(self.covered.any(axis=0))
        if len(rows) == 0:
            return None
        return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1

    @cached_property
    def edge(self) -> np.ndarray:
        """(h, w) bool: pixels whose 3x3 neighbourhood is partly covered and partly not.

        Cached: a reference frame is compared with every student of a batch.
        """
        c = np.pad(self.covered, 1, mode="edge")  # the image border is not a silhouette
        h, w = self.covered.shape
        any_, all_ = np.zeros((h, w), bool), np.ones((h, w), bool)
        for dy in range(3):
            for dx in range(3):
                window = c[dy:dy + h, dx:dx + w]
                any_ |= window
                all_ &= window
        return any_ & ~all_

    @classmethod
    def from_planes(cls, planes: np.ndarray, covered: np.ndarray, nonfinite: np.ndarray) -> Frame:
        """A frame known only in 8-bit units (from the reference cache)."""
        frame = cls(None, covered, nonfinite)
        frame.__dict__["planes"] = planes
        return frame

    def to_u8(self) -> np.ndarray:
        """(h, w, 3) uint8 for pictures; NaN/Inf shown as magenta."""
        out = np.ascontiguousarray(np.moveaxis(self.planes, 0, -1))
        out[self.nonfinite] = (255, 0, 255)
        return out
