"""The render server's messages: one frozen dataclass per request and per reply.

The parent (server.RemoteGL) sends requests; the child (server.serve) answers
`Compile` and `Render` with exactly one reply each, in order, and answers nothing else. Every
message travels pickled over a pipe between two of our own processes (`send`, `receive`);
nothing here is ever read from a file.
"""

from __future__ import annotations

import enum
import pickle
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

if TYPE_CHECKING:
    import numpy as np

    from ..contract import ActiveVar, BindingPlan
    from ..frame import DrawState, Texture
    from ..glsl import ShaderSource, SourceProblem
    from .seam import FaultKind


class Op(enum.Enum):
    COMPILE = "compile"
    MESH = "mesh"
    TEXTURE = "texture"
    RENDER = "render"
    RELEASE = "release"


# -- requests ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Compile:
    op: ClassVar[Op] = Op.COMPILE
    rid: int
    vertex: ShaderSource
    fragment: ShaderSource


@dataclass(frozen=True)
class MeshData:
    """A mesh's arrays, sent once per server; renders name it by key."""

    op: ClassVar[Op] = Op.MESH
    key: str
    positions: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray | None


@dataclass(frozen=True)
class TextureData:
    """A texture's pixels, sent once per server; renders name it by key."""

    op: ClassVar[Op] = Op.TEXTURE
    texture: Texture


@dataclass(frozen=True)
class Render:
    op: ClassVar[Op] = Op.RENDER
    rid: int
    program: int  # the rid of its Compile
    plan: BindingPlan
    mesh_key: str
    passes: list[dict[str, np.ndarray]]
    size: tuple[int, int]
    background: tuple[float, float, float]
    state: DrawState  # its textures by key only


@dataclass(frozen=True)
class Release:
    op: ClassVar[Op] = Op.RELEASE
    program: int


Request = Compile | MeshData | TextureData | Render | Release


# -- replies -------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Ready:
    environment: dict[str, str]


@dataclass(frozen=True)
class NoGL:
    reason: str


@dataclass(frozen=True)
class Problems:
    rid: int
    problems: list[SourceProblem]


@dataclass(frozen=True)
class Compiled:
    rid: int
    active: list[ActiveVar]


@dataclass(frozen=True)
class Frames:
    """Per pass, inside the covered box only (the render worked it out): the 8-bit planes and one
    byte of flags a pixel (1: covered, 2: NaN or Inf); then the box, the colour around it and the
    frame's size (server._packed). A quarter of the float frame's bytes a pixel, in the box alone
    (about a seventh of them on the lecture's scenes), and cheap to split again."""

    rid: int
    frames: list[tuple[Any, Any, tuple[int, int, int, int] | None, Any, tuple[int, int]]]


@dataclass(frozen=True)
class Fault:
    rid: int
    kind: FaultKind  # "crash" | "memory"
    message: str


@dataclass(frozen=True)
class Closed:
    """Not sent: what the parent's reader puts in the queue when the child's pipe ends."""


Reply = Ready | NoGL | Problems | Compiled | Frames | Fault | Closed


_OUT_OF_BAND = 32 * 1024  # bytes: an array this large travels as it is, after the pickle


def send(conn: Any, message: object) -> None:
    """One message over a multiprocessing connection: its pickle, then each array it holds as the
    array lies in memory (pickle protocol 5's out-of-band buffers). Frames are most of what
    travels, and this way no side copies them into or out of a pickle: a third of the CPU that
    `conn.send` and `conn.recv` take for a scene's frames."""
    buffers: list[pickle.PickleBuffer] = []

    def in_band(buffer: pickle.PickleBuffer) -> bool:  # small ones (uniform values) stay in the pickle
        if buffer.raw().nbytes < _OUT_OF_BAND:
            return True
        buffers.append(buffer)
        return False

    head = pickle.dumps(message, protocol=5, buffer_callback=in_band)
    conn.send_bytes(len(buffers).to_bytes(4, "little") + head)
    for buffer in buffers:
        conn.send_bytes(buffer.raw())


def receive(conn: Any) -> Any:
    """A message `send` sent; its arrays are read-only views of the bytes received."""
    head = conn.recv_bytes()
    buffers = [conn.recv_bytes() for _ in range(int.from_bytes(head[:4], "little"))]
    return pickle.loads(memoryview(head)[4:], buffers=buffers)
