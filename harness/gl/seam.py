"""The seam between grading and GL: what every GL backend offers, and the values they share.

Three backends satisfy `GLBackend`: context.GLContext (this process's EGL context),
server.RemoteGL (a render server in a child process, for student code) and
fake.FakeGL (a rasteriser in numpy, for testing the grading logic without EGL). The grading
code (grading/run.py) only ever talks to this protocol.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, Protocol, runtime_checkable

if TYPE_CHECKING:
    import numpy as np

    from ..contract import ActiveVar, BindingPlan
    from ..frame import DrawState, Frame, Mesh
    from ..glsl import ShaderSource, SourceProblem


@dataclass
class Program:
    """A linked program and what it exposes, as the driver reports it."""

    gl: Any  # the backend's handle: a moderngl.Program, a render server's number for it, a fake shader
    active: list[ActiveVar]
    vaos: dict[tuple[str, float], Any] = field(default_factory=dict)  # (mesh key, normal w) -> vertex array
    generation: int = 0  # which GL context it belongs to: a restarted server knows none of the old ones


@dataclass(frozen=True)
class Done:
    """A render already finished; the render server returns tickets that finish later."""

    frames: list[Frame]

    def result(self) -> list[Frame]:
        return self.frames


FaultKind = Literal["timeout", "crash", "memory"]


class RenderFault(Exception):
    """The student's program hung or took the driver down: a result (the case's error), not a
    tool error. `scene`: the reference's own render of the scene ran out of time, the scene's fault."""

    def __init__(self, kind: FaultKind, message: str, *, scene: bool = False) -> None:
        super().__init__(message)
        self.kind: FaultKind = kind
        self.message = message
        self.scene = scene


class Rendered(Protocol):
    """A render, finished or in flight (the render server's ticket): `result()` gives its frames,
    waiting for them the first time, or raises RenderFault."""

    def result(self) -> list[Frame]: ...


@runtime_checkable
class GLBackend(Protocol):
    """What grading asks of GL, in this order:

    1. `environment()`: the GL stack's names and versions (results and cache keys carry them).
    2. `compile(vertex, fragment)`: a linked `Program`, or the driver's problems as data.
    3. `submit_passes(program, plan, mesh, passes, ...)`: one request that draws every pass of a
       scene side by side; it returns at once with a `Rendered`, so the next scene can be queued
       while this one draws. Its frames come in the order of `passes`.
    4. `release(program)`: the program is done with (a student's, once graded).

    A backend may lose its context at any step (a render server killed by a loop or a crash):
    the step raises RenderFault, `generation` grows, and every `Program` of an older generation
    is gone; the next `compile` or `submit_passes` starts a fresh context. Meshes and textures
    are the caller's data and are sent again as needed.
    """

    generation: int  # grows when the backend's context is replaced: programs of an older one are gone

    def environment(self) -> dict[str, str]: ...

    def compile(self, vertex: ShaderSource, fragment: ShaderSource,
                whose: str = "student") -> Program | list[SourceProblem]: ...

    def submit_passes(self, program: Program, plan: BindingPlan, mesh: Mesh, passes: list[dict[str, np.ndarray]],
                      size: tuple[int, int], background: tuple[float, float, float],
                      state: DrawState = ..., whose: str = "student") -> Rendered: ...

    def release(self, program: Program) -> None: ...
