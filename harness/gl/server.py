"""Student code runs here: a child process that owns the GL context and only renders.

The parent sends requests (compile, mesh, render) and reads replies on a background thread, so
it compares one scene while the child renders the next, and a reply that never comes is a
timeout rather than a hang. Comparing, scoring and reporting stay in the parent: the child runs
nothing but the driver and the student's shaders, under a memory cap, and can be killed at
any moment. A killed or crashed child is replaced on the next request.

The child imports only numpy, moderngl and the GL module; it is forked early, so its start-up
overlaps with the parent parsing the assignment.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import os
import queue
import resource
import signal
import sys
import threading
import time
import traceback
from collections import deque
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from .. import limits
from ..errors import GLEnvironmentError, MachineError
from ..limits import Budget
from . import protocol
from .protocol import (
    Closed,
    Compile,
    Compiled,
    Fault,
    Frames,
    MeshData,
    NoGL,
    Problems,
    Ready,
    Release,
    Render,
    Reply,
    Request,
    TextureData,
)
from .seam import RenderFault

# Nothing heavy at import time: the CLI imports this module before forking the server, and every
# millisecond spent here delays the fork (numpy and the GL module are imported where used).
if TYPE_CHECKING:
    import numpy as np

    from ..contract import BindingPlan
    from ..frame import DrawState, Frame, Mesh
    from ..glsl import ShaderSource, SourceProblem
    from .seam import Program

_TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def cpu_seconds(pid: int) -> float | None:
    """User + system CPU time of a process and all its threads (Linux /proc), None if unknown.
    Read with os calls, not pathlib (a fifth of the time): asked at every reply of a render."""
    try:
        fd = os.open(f"/proc/{pid}/stat", os.O_RDONLY)
        try:
            fields = os.read(fd, 4096).rsplit(b")", 1)[1].split()
        finally:
            os.close(fd)
        return (int(fields[11]) + int(fields[12])) / _TICK
    except (OSError, IndexError, ValueError):
        return None


def address_space_mb() -> float | None:
    """This process's address space now (Linux /proc), None if unknown."""
    try:
        fd = os.open("/proc/self/statm", os.O_RDONLY)
        try:
            return int(os.read(fd, 256).split()[0]) * os.sysconf("SC_PAGE_SIZE") / 2**20
        finally:
            os.close(fd)
    except (OSError, IndexError, ValueError):
        return None


def process_context(memory_mb: int = limits.MEMORY_MB) -> Any:
    """How to start a helper process (a render server, a batch worker) from this one: fork is
    cheap, but then pay for a clean interpreter (forkserver) where a forked child could not start
    GL: forked from a process with a live EGL context, it hangs in the driver; forked from one
    that holds more than half the render server's address space cap `memory_mb` (a notebook with
    its data loaded), it inherits that address space, and the driver, which takes some 500 MB
    more to start, fails under the cap (EGL_NOT_INITIALIZED)."""
    context = sys.modules.get(__name__.rpartition(".")[0] + ".context")  # gl/context.py, by either package name
    has_gl = context is not None and context.GLContext._instance is not None
    large = (address_space_mb() or 0.0) > memory_mb / 2
    return mp.get_context("forkserver" if has_gl or large else "fork")


def serve(conn: Any, parent_end: Any, software: bool, memory_mb: int) -> None:
    """The child's loop. Never returns: exits through os._exit, skipping teardown."""
    from ..children import as_helper

    as_helper()
    parent_end.close()  # else the parent's death never reads as end-of-file here
    try:
        cap = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    except (ValueError, OSError):
        pass
    from ..frame import Mesh
    from .context import GLContext

    GLContext._instance = None  # a context inherited through fork would be unusable

    def send(message: Reply) -> None:
        try:
            protocol.send(conn, message)
        except (OSError, ValueError):  # the parent is gone: nobody is left to tell
            os._exit(0)

    try:
        gl = GLContext.get(software=software)
        send(Ready(gl.environment()))
    except BaseException as exc:
        send(NoGL(str(exc)))
        os._exit(0)
    programs: dict[int, Program] = {}
    meshes: dict[str, Mesh] = {}
    while True:
        try:
            request: Request | None = protocol.receive(conn)
        except (EOFError, OSError):
            request = None
        if request is None:
            os._exit(0)
        rid = getattr(request, "rid", 0)
        try:
            if isinstance(request, Compile):
                compiled = gl.compile(request.vertex, request.fragment)
                if isinstance(compiled, list):
                    send(Problems(rid, compiled))
                else:
                    programs[rid] = compiled
                    send(Compiled(rid, compiled.active))
            elif isinstance(request, MeshData):
                meshes[request.key] = Mesh(request.positions, request.normals, request.key, request.uvs)
            elif isinstance(request, TextureData):
                gl.add_texture(request.texture)
            elif isinstance(request, Render):
                frames = gl.render_passes(programs[request.program], request.plan, meshes[request.mesh_key],
                                          request.passes, request.size, request.background, request.state)
                send(Frames(rid, [_packed(f) for f in frames]))
            elif isinstance(request, Release):
                program = programs.pop(request.program, None)
                if program is not None:
                    gl.release(program)
        except MemoryError:
            send(Fault(rid, "memory", f"the shader ran out of memory (cap {memory_mb} MB)"))
            os._exit(1)
        except BaseException as exc:  # a driver error or a bug of ours: report it and stop
            send(Fault(rid, "crash", f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}"))
            os._exit(1)


def _packed(frame: Frame) -> tuple[Any, Any, tuple[int, int, int, int] | None, Any, tuple[int, int]]:
    """A frame as it travels (protocol.Frames): its planes and flags inside the covered box only,
    the colour around it and the frame's size. Outside the box every pixel holds the clear colour
    and covers nothing, so that is all of it, in about 0.6 of the bytes."""
    import numpy as np

    from ..frame import is_shared

    h, w = frame.covered.shape
    box = frame.box
    top, bottom, left, right = box or (0, 0, 0, 0)
    planes = frame.planes
    y, x = (0, 0) if top > 0 or left > 0 else (h - 1, w - 1)  # a pixel outside the box, if any is
    inside = (slice(top, bottom), slice(left, right))
    flags: np.ndarray = frame.covered[inside].view(np.uint8)
    if not is_shared(frame.nonfinite):
        flags = flags | (frame.nonfinite[inside].view(np.uint8) << 1)
    return (np.ascontiguousarray(planes[(slice(None), *inside)]), np.ascontiguousarray(flags), box,
            planes[:, y, x].copy(), (h, w))


def _unpacked(crop: np.ndarray, flags: np.ndarray, box: tuple[int, int, int, int] | None, fill: np.ndarray,
              size: tuple[int, int]) -> Frame:
    """The frame `_packed` sent: its masks made whole, its planes whole when first asked for."""
    import numpy as np

    from ..frame import Frame

    top, bottom, left, right = box or (0, 0, 0, 0)
    inside = (slice(top, bottom), slice(left, right))
    covered_in, nonfinite_in = _split(flags)
    covered = np.zeros(size, bool)
    covered[inside] = covered_in
    nonfinite = None
    if nonfinite_in is not None:
        nonfinite = np.zeros(size, bool)
        nonfinite[inside] = nonfinite_in
    return Frame.from_window(covered, nonfinite, (top, bottom, left, right), crop, fill, exact=True)


def _split(flags: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """(covered, nonfinite) from the flags byte: each bit taken out is 0 or 1, a valid bool.
    nonfinite None: no NaN anywhere (frames without NaN share one mask: Frame._made)."""
    covered = (flags & 1).view(bool)
    return covered, (flags >> 1).view(bool) if flags.max(initial=0) > 1 else None


@dataclass
class Ticket:
    """A render in flight; `result()` waits for it (or raises RenderFault)."""

    client: RemoteGL
    rid: int
    generation: int
    sent: float = field(default_factory=time.monotonic)
    _frames: list[Frame] | None = None

    def result(self) -> list[Frame]:
        """The frames; the first call waits, later ones return the same frames."""
        if self._frames is None:
            reply = self.client._wait(self)
            assert isinstance(reply, Frames)
            self._frames = [_unpacked(*frame) for frame in reply.frames]
        return self._frames


@dataclass(frozen=True)
class _Pending:
    """A request the child has not answered yet, with what it may take and whose it is."""

    rid: int
    cpu_limit: float
    whose: str  # "student" | "reference": whose fault a timeout is
    message: Request | None = None  # what to send again after a restart (Compile and Render)
    counted: bool = True  # its CPU time counts against the submission's (a compile's does not)
    retried: bool = False  # drawn again already, with limits.RETRY_FACTOR times its limit


class RemoteGL:
    """The parent's side of a render server: the same calls as GLContext, answered by the child."""

    def __init__(self, *, software: bool = False, memory_mb: int = limits.MEMORY_MB,
                 start_timeout_s: float = limits.START_TIMEOUT_S) -> None:
        self.software = software
        self.memory_mb = memory_mb
        self.start_timeout_s = start_timeout_s
        self.budget = Budget(total_cpu_s=None, wall_s=None)  # until a submission sets its own (`begin`)
        self.generation = 0
        self._proc: Any = None
        self._conn: Any = None
        self._replies: queue.Queue[Reply] = queue.Queue()
        self._outbox: queue.Queue[Request | None] = queue.Queue()
        self._early: dict[int, Reply] = {}
        self._ahead: dict[tuple[ShaderSource, ShaderSource], Ticket] = {}  # compile_ahead's, not yet claimed
        self._ids = itertools.count(1)
        self._meshes: set[str] = set()
        self._textures: set[str] = set()
        self._environment: dict[str, str] | None = None
        self._progress = 0.0  # when the child last answered: the clock of the request it works on
        self._cpu_mark: float | None = None  # the child's CPU time then (it uses none while idle)
        self._cpu_spent = 0.0  # by the requests since `begin`
        self._wall_end: float | None = None  # monotonic time the submission's backstop ends
        self._queue: deque[_Pending] = deque()  # sent, not answered, in order
        self._threads: list[threading.Thread] = []  # this server's reader and writer
        # what a restart for a retry sends again (`_redraw`): the live programs, meshes and textures
        self._programs: dict[int, Compile] = {}
        self._mesh_data: dict[str, MeshData] = {}
        self._texture_data: dict[str, TextureData] = {}
        self._discard: set[int] = set()  # replies to requests sent again only to rebuild the child's state

    # -- process -----------------------------------------------------------------------------------

    def start(self) -> RemoteGL:
        if self._proc is not None:
            return self
        ctx = process_context(self.memory_mb)
        self._conn, child = ctx.Pipe()
        process = ctx.Process
        self._proc = process(target=serve, args=(child, self._conn, self.software, self.memory_mb), daemon=True)
        self._proc.start()
        child.close()
        self.generation += 1
        self._replies = queue.Queue()
        self._early = {}
        self._ahead = {}
        self._meshes = set()
        self._textures = set()
        self._programs, self._mesh_data, self._texture_data, self._discard = {}, {}, {}, set()
        self._environment = None
        self._queue = deque()
        self._cpu_mark = None
        self._outbox = queue.Queue()
        self._threads = [threading.Thread(target=self._read, args=(self._conn, self._replies), daemon=True),
                         threading.Thread(target=self._write, args=(self._conn, self._outbox), daemon=True)]
        for t in self._threads:
            t.start()
        return self

    @staticmethod
    def _write(conn: Any, outbox: queue.Queue[Request | None]) -> None:
        # Requests carry meshes and uniform values: a busy child stops reading and the socket
        # fills. Sending from this thread keeps the caller free to time out instead of blocking.
        while True:
            message = outbox.get()
            try:
                protocol.send(conn, message)
            except (OSError, ValueError):
                return
            if message is None:
                return

    @staticmethod
    def _read(conn: Any, replies: queue.Queue[Reply]) -> None:
        while True:
            try:
                replies.put(protocol.receive(conn))
            except (EOFError, OSError):
                replies.put(Closed())
                return

    def _ready(self) -> None:
        if self._environment is not None:
            return
        self.start()
        try:
            reply = self._replies.get(timeout=self.start_timeout_s)
        except queue.Empty:
            self.kill()
            raise GLEnvironmentError("the GL context took too long to start",
                                     hint="run `shadergrade doctor`") from None
        if isinstance(reply, Ready):
            self._environment = reply.environment
            self._progress = time.monotonic()
            self._cpu_mark = cpu_seconds(self._proc.pid)
            return
        self.kill()
        reason = reply.reason if isinstance(reply, NoGL) else "the render process died while starting GL"
        raise GLEnvironmentError(f"cannot render: {reason}", hint="run `shadergrade doctor` to see what is missing")

    def kill(self) -> None:
        if self._proc is not None:
            if self._proc.is_alive():
                self._proc.kill()
            self._proc.join(5)
        self._outbox.put(None)  # the writer stops here, the reader at the end of the dead child's pipe
        for t in self._threads:
            t.join(5)  # none outlives its server: the next server is forked from a single-threaded process
        self._threads = []
        if self._conn is not None:
            self._conn.close()
        self._proc = self._conn = None
        self._environment = None

    def close(self, *, wait: bool = True) -> None:
        """Stop the child after the requests still queued. wait=False, for a process about to exit:
        nobody waits for a GL driver's teardown (10-20 ms); the child stops at the end of its
        queue, or is killed when this process ends (children.as_helper: PDEATHSIG), so a
        student's endless loop never outlives the grader."""
        if self._proc is not None and self._proc.is_alive() and self._conn is not None:
            self._outbox.put(None)
            if not wait:
                return
            self._proc.join(2)
        self.kill()

    # -- time --------------------------------------------------------------------------------------

    def begin(self, budget: Budget) -> None:
        """A new submission: its requests share `budget` from now on."""
        self.budget = budget
        self._cpu_spent = 0.0
        self._wall_end = time.monotonic() + budget.wall_s if budget.wall_s is not None else None

    def _check_time(self) -> None:
        """Kill the child when the request it works on has used up its CPU limit (or the
        submission its budget); a wall-clock backstop catches a child that hangs without computing."""
        if not self._queue:
            return
        head, budget = self._queue[0], self.budget
        now = time.monotonic()
        cpu = cpu_seconds(self._proc.pid) if self._proc is not None else None
        spent = (cpu - self._cpu_mark) if cpu is not None and self._cpu_mark is not None else now - self._progress
        fault = None
        if spent > head.cpu_limit:
            if isinstance(head.message, Render) and not head.retried:
                self._redraw()  # near the limit, a verdict must not depend on the machine's luck: once more
                return
            tries = (f"{head.cpu_limit / limits.RETRY_FACTOR:g} s (and after {head.cpu_limit:g} s on a second try)"
                     if head.retried else f"{head.cpu_limit:g} s")
            fault = RenderFault("timeout", f"stopped after {tries}", scene=head.whose == "reference")
        elif head.counted and budget.total_cpu_s is not None and self._cpu_spent + spent > budget.total_cpu_s:
            fault = RenderFault("timeout", f"stopped after {budget.total_cpu_s:g} s for the whole submission")
        elif now - self._progress > budget.request_wall_s(head.cpu_limit):
            fault = RenderFault("timeout", f"stopped after {now - self._progress:.0f} s without an answer")
        elif self._wall_end is not None and now > self._wall_end:
            fault = RenderFault("timeout", f"stopped after {budget.wall_s:g} s for the whole submission")
        if fault is not None:
            self.kill()
            raise fault

    # -- requests ----------------------------------------------------------------------------------

    def _send(self, message: Request, work: float = limits.REFERENCE_WORK, whose: str = "student") -> None:
        """`work`: pixels x passes a render draws, which scales its CPU limit. A compile has a limit
        of its own and does not count against the submission's time: how long the driver takes
        depends on what its shader cache holds, which no verdict may."""
        if self._conn is None:
            raise RenderFault("crash", "the render process is gone")
        if isinstance(message, Compile):
            self._programs[message.rid] = message
            self._enqueue(_Pending(message.rid, limits.COMPILE_CPU_S, whose, message, counted=False))
        elif isinstance(message, Render):
            self._enqueue(_Pending(message.rid, self.budget.request_limit(work), whose, message))
        elif isinstance(message, MeshData):
            self._mesh_data[message.key] = message
        elif isinstance(message, TextureData):
            self._texture_data[message.texture.key] = message
        elif isinstance(message, Release):
            self._programs.pop(message.program, None)
        self._outbox.put(message)

    def _enqueue(self, pending: _Pending) -> None:
        if not self._queue:
            self._progress = time.monotonic()  # an idle child starts on this one now
        self._queue.append(pending)

    def _redraw(self) -> None:
        """The render at the head of the queue ran out of its CPU limit: draw it again, once, on a
        fresh child, with limits.RETRY_FACTOR times the limit, and everything queued after it, as
        if nothing had happened (the same request ids, the same generation: every ticket and
        program stays good). The first try's time does not count against the submission's. A
        shader that needs somewhat more than the limit then passes on every run, whatever the
        machine's load did to the first try; one that needs far more times out on every run."""
        pending = list(self._queue)
        head = pending[0]
        programs, meshes, textures = dict(self._programs), dict(self._mesh_data), dict(self._texture_data)
        early, ahead, generation = self._early, self._ahead, self.generation
        self.kill()
        self.start()
        self.generation, self._early, self._ahead = generation, early, ahead
        self._ready()
        queued = {p.rid for p in pending}
        for rid, compile_ in programs.items():  # the programs the old child had: rebuilt, their answers known
            if rid not in queued:
                self._discard.add(rid)
                self._send(compile_, whose="reference")
        for data in meshes.values():
            self._send(data)
        for texture in textures.values():
            self._send(texture)
        self._meshes, self._textures = set(meshes), set(textures)
        for p in pending:
            assert p.message is not None
            if isinstance(p.message, Compile):
                self._send(p.message, whose=p.whose)
            else:
                self._enqueue(replace(p, cpu_limit=p.cpu_limit * limits.RETRY_FACTOR, retried=True)
                              if p is head else p)
                self._outbox.put(p.message)

    def _wait(self, ticket: Ticket) -> Reply:
        if ticket.generation != self.generation:
            raise RenderFault("crash", "the render process was restarted")
        while ticket.rid not in self._early:
            try:
                reply = self._replies.get(timeout=limits.POLL_S)
            except queue.Empty:
                self._check_time()
                continue
            self._progress = time.monotonic()
            cpu = cpu_seconds(self._proc.pid) if self._proc is not None else None
            if cpu is not None and self._cpu_mark is not None and (not self._queue or self._queue[0].counted):
                self._cpu_spent += cpu - self._cpu_mark
            self._cpu_mark = cpu
            if isinstance(reply, Closed):
                self._proc.join(1)
                code = self._proc.exitcode
                self.kill()
                if code == -signal.SIGKILL:  # not ours (we never wait for a child we kill), nor the driver's
                    raise MachineError("the render process was killed from outside (SIGKILL: the out-of-memory "
                                       "killer, or an administrator)",
                                       hint="this is no fault of the shader: grade again (batch: --resume) once the "
                                            "machine has memory to spare")
                how = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
                raise RenderFault("crash", f"the GL driver crashed ({how})")
            if self._queue:
                self._queue.popleft()
            if isinstance(reply, Fault):
                self.kill()
                raise RenderFault(reply.kind, reply.message.splitlines()[0])
            if isinstance(reply, (Problems, Compiled, Frames)):
                if reply.rid in self._discard:
                    self._discard.discard(reply.rid)
                else:
                    self._early[reply.rid] = reply
        return self._early.pop(ticket.rid)

    def environment(self) -> dict[str, str]:
        self._ready()
        assert self._environment is not None
        return dict(self._environment)

    def compile_ahead(self, vertex: ShaderSource, fragment: ShaderSource) -> None:
        """Send a student's program now, even before the child has made its GL context (the
        request waits in the pipe): `compile` of the same sources takes its answer. The child
        compiles while the grader imports and plans, instead of waiting for them."""
        ahead = self._ahead.get((vertex, fragment))
        if self._conn is None or (ahead is not None and ahead.generation == self.generation):
            return  # sent already (grade sends it while the assignment is validated, then Worker.grade)
        rid = next(self._ids)
        self._send(Compile(rid, vertex, fragment))
        self._ahead[(vertex, fragment)] = Ticket(self, rid, self.generation)

    def drop_ahead(self) -> None:
        """Forget the programs compiled ahead and never asked for (a grade that stopped before
        binding): released in the child, whose answer is then never waited for."""
        for ticket in self._ahead.values():
            if ticket.generation == self.generation and self._conn is not None:
                self._send(Release(ticket.rid))
        self._ahead = {}

    def compile(self, vertex: ShaderSource, fragment: ShaderSource,
                whose: str = "student") -> Program | list[SourceProblem]:
        self._ready()
        ticket = self._ahead.pop((vertex, fragment), None)
        if ticket is None or ticket.generation != self.generation:
            ticket = Ticket(self, next(self._ids), self.generation)
            self._send(Compile(ticket.rid, vertex, fragment), whose=whose)
        reply = self._wait(ticket)
        if isinstance(reply, Problems):
            return reply.problems
        assert isinstance(reply, Compiled)
        from .seam import Program

        return Program(ticket.rid, reply.active, generation=self.generation)

    def submit_passes(self, program: Program, plan: BindingPlan, mesh: Mesh, passes: list[dict[str, np.ndarray]],
                      size: tuple[int, int], background: tuple[float, float, float],
                      state: DrawState | None = None, whose: str = "student") -> Ticket:
        from ..frame import DrawState

        if program.generation != self.generation:
            raise RenderFault("crash", "the render process was restarted")
        if mesh.key not in self._meshes:
            self._send(MeshData(mesh.key, mesh.positions, mesh.normals, mesh.uvs))
            self._meshes.add(mesh.key)
        state = state or DrawState()
        for _, texture in state.textures:  # pixels once per server; the requests name them by key
            if texture.key not in self._textures:
                self._send(TextureData(texture))
                self._textures.add(texture.key)
        state = replace(state, textures=tuple((name, t.by_key()) for name, t in state.textures))
        rid = next(self._ids)
        self._send(Render(rid, program.gl, plan, mesh.key, passes, size, background, state),
                   work=size[0] * size[1] * len(passes), whose=whose)
        return Ticket(self, rid, self.generation)

    def release(self, program: Program) -> None:
        if program.generation == self.generation and self._conn is not None:
            try:
                self._send(Release(program.gl))
            except RenderFault:
                pass
