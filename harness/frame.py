"""What a render produces, as plain arrays (no GL)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Frame:
    rgb: np.ndarray  # (h, w, 3) float32 as the shader wrote it (not clamped); row 0 is the top
    covered: np.ndarray  # (h, w) bool: some fragment passed the depth test
    nonfinite: np.ndarray  # (h, w) bool: a covered pixel holding NaN or Inf

    def to_u8(self) -> np.ndarray:
        """As a UNORM8 window would show it: clamped to [0, 1], rounded; NaN shown as magenta."""
        clean = np.nan_to_num(self.rgb, nan=0.0, posinf=1.0, neginf=0.0)
        out = np.rint(np.clip(clean, 0.0, 1.0) * 255.0).astype(np.uint8)
        out[self.nonfinite] = (255, 0, 255)
        return out
