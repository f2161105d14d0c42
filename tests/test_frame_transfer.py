"""A render's frames travel from the render server inside their covered box only (gl/server.py
`_packed`, `_unpacked`): what arrives is the frame that was drawn, pixel for pixel, whatever it
covers. No GL: frames made as GL draws them (`Frame.drawn`), through the real pipe protocol."""

from __future__ import annotations

import multiprocessing as mp
import threading

import numpy as np
import pytest

from shadergrade.frame import Frame, is_shared
from shadergrade.gl import protocol
from shadergrade.gl.server import _packed, _unpacked


def drawn(kind: str) -> Frame:
    """A frame as render_passes makes it: float colours on a cleared 96 x 128 framebuffer."""
    h, w = 96, 128
    rng = np.random.default_rng(5)
    rgb = np.empty((h, w, 3), np.float32)
    rgb[:] = (0.1, 0.2, 0.3)  # the clear colour
    covered = np.zeros((h, w), bool)
    if kind == "sphere":
        yy, xx = np.mgrid[:h, :w]
        covered = (yy - 40) ** 2 + (xx - 70) ** 2 < 30 ** 2
    elif kind in ("whole", "nan"):
        covered[:] = True
    elif kind == "corner":  # the box touches the top left corner: the clear colour is read elsewhere
        covered[:20, :30] = True
    rgb[covered] = rng.uniform(-0.2, 1.3, (int(covered.sum()), 3))
    if kind == "nan":
        rgb[10:12, 5:9, 1] = np.nan
        rgb[50, 60, 0] = np.inf
    return Frame.drawn(rgb, covered)


@pytest.mark.parametrize("kind", ["sphere", "whole", "nan", "corner", "empty"])
def test_a_frame_arrives_as_it_was_drawn(kind):
    sent = drawn(kind)
    parent, child = mp.Pipe()
    message = protocol.Frames(1, [_packed(sent)])
    writer = threading.Thread(target=protocol.send, args=(child, message))
    writer.start()
    try:
        got = protocol.receive(parent)
    finally:
        writer.join()
        parent.close()
        child.close()
    [frame] = [_unpacked(*f) for f in got.frames]
    assert frame.box == sent.box
    assert np.array_equal(frame.covered, sent.covered) and np.array_equal(frame.nonfinite, sent.nonfinite)
    assert is_shared(frame.nonfinite) == is_shared(sent.nonfinite) == (kind != "nan")
    top, bottom, left, right = sent.box or (0, 0, 0, 0)
    assert np.array_equal(frame.planes_in(top, bottom, left, right), sent.planes[:, top:bottom, left:right])
    assert np.array_equal(frame.planes, sent.planes) and np.array_equal(frame.valid, sent.valid)
    planes, flags = got.frames[0][:2]
    assert planes.nbytes + flags.nbytes == 4 * (bottom - top) * (right - left)  # the box, nothing around it
