"""Textures a scene binds to a student's samplers: a solid colour or an image file, as RGBA8.

Textures are not graded (the reference shaders sample none); they are there so that a shader
written for a framework that binds one renders what it rendered there. Image files were checked
when the assignment was validated (assignment.py); here they are only decoded.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from .errors import SceneError
from .frame import Texture


def build_texture(value: tuple[float, ...] | str) -> Texture:
    """A colour (RGB or RGBA, 0..1) as a 1x1 texture, or an image file (rows flipped: GL's row 0 is the bottom)."""
    if not isinstance(value, str):
        rgba = tuple(int(round(255 * c)) for c in (*value, 1.0)[:4])
        return Texture.solid(rgba)  # type: ignore[arg-type]
    from PIL import Image  # only scenes with an image texture pay for the import

    path = Path(value)
    try:
        with Image.open(path) as image:
            pixels = np.asarray(image.convert("RGBA"), np.uint8)[::-1]
    except (OSError, ValueError) as exc:
        raise SceneError(f"texture {path}: cannot read it ({exc})") from None
    pixels = np.ascontiguousarray(pixels)
    key = "image:" + hashlib.sha1(pixels.tobytes() + str(pixels.shape).encode()).hexdigest()
    return Texture(key, pixels)
