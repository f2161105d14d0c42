"""The seam between grading and GL: what every GL backend offers, and the values they share.

Three backends satisfy `GLBackend`: render.GLContext (this process's EGL context),
server.RemoteGL (a render server in a child process, for student code) and
fakegl.FakeGL (a rasteriser in numpy, for testing the grading logic without EGL). The grading
code (grading/run.py) only ever talks to this protocol.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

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


class Rendered(Protocol):
    """A render, finished or in flight: `result()` gives its frames (or raises RenderFault)."""

    def result(self) -> list[Frame]: ...


@runtime_checkable
class GLBackend(Protocol):
    generation: int  # grows when the backend's context is replaced: programs of an older one are gone

    def environment(self) -> dict[str, str]: ...

    def compile(self, vertex: ShaderSource, fragment: ShaderSource,
                whose: str = "student") -> Program | list[SourceProblem]: ...

    def submit_passes(self, program: Program, plan: BindingPlan, mesh: Mesh, passes: list[dict[str, np.ndarray]],
                      size: tuple[int, int], background: tuple[float, float, float],
                      state: DrawState = ..., whose: str = "student") -> Rendered: ...

    def release(self, program: Program) -> None: ...
