"""Every limit shadergrade applies, with its default, in one place (docs/security.md says why).

Time limits are CPU time of the render server, so that a verdict does not depend on how busy the
machine is; wall-clock time is only a backstop for a process that hangs without computing.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

# -- the render server (gl/server.py) -----------------------------------------------------------
REQUEST_CPU_S = 2.0  # one scene and its term passes at REFERENCE_WORK; a Phong shader needs 10-40 ms
REFERENCE_WORK = 256 * 256 * 4  # pixels x passes the request limit is stated for; bigger requests scale it
COMPILE_CPU_S = 30.0  # compiling a program, llvmpipe's machine code included; not part of SUBMISSION_CPU_S
RETRY_FACTOR = 2.0  # a render that runs out of its limit is drawn again, once, with this many times it
SUBMISSION_CPU_S = 60.0  # all of one submission's requests
SUBMISSION_WALL_S = 600.0  # the backstop for a whole submission
REQUEST_WALL_MIN_S = 60.0  # the backstop for one request: this, or 30 x its CPU limit if more
MEMORY_MB = 2048  # the render server's address space
START_TIMEOUT_S = 60.0  # creating the GL context
POLL_S = 0.1  # how often a wait looks at the render server's CPU clock

# -- student files ----------------------------------------------------------------------------------
MAX_SOURCE_BYTES = 256 * 1024  # a shader (a real one is a few KB)
MAX_PAGE_BYTES = 1024 * 1024  # a web page or script a WebGL submission keeps its shaders in
MAX_PAGES_READ = 20  # of those, in one submission folder
MAX_FILES_SCANNED = 200  # entries of a submission folder looked at
MAX_NESTING = 3  # an upload of the folder itself, perhaps zipped with its parent: no deeper
MAX_ZIP_BYTES = 20 * 2**20  # a student's zip, unpacked
MAX_ZIP_ENTRIES = 200
MAX_ENTRY_BYTES = 2 * 2**20  # one file of a zip or of the flat layout

# -- instructor files --------------------------------------------------------------------------------
MAX_YAML_BYTES = 2**20
MAX_YAML_VALUES = 20_000  # every value a YAML document stands for, aliases expanded
MAX_YAML_DEPTH = 40
MAX_OBJ_BYTES = 32 * 2**20
MAX_TRIANGLES = 200_000  # a scene's mesh
MAX_LIGHTS = 8  # a scene's lights (OpenGL's fixed function had 8; the textbooks' chapters use up to 6)
MAX_SCENE_POINTS = 1_000_000  # a scene's points: what results.jsonl's readers accept (batch/rows.py) stays far above
MAX_TEXTURE_BYTES = 16 * 2**20
MAX_TEXTURE_SIDE = 4096

# -- caches ------------------------------------------------------------------------------------------
MAX_CACHE_BYTES = 1 << 30  # the reference frames on disk, pruned least recently used first
MAX_FRAME_BYTES = 112 * 2**20  # reference frames one Session keeps in memory (beyond: from disk again)


@dataclass(frozen=True)
class Budget:
    """What one submission's renders may take, in CPU time of the render server (so that a verdict
    never depends on how busy the machine is), and the render server's own limits: the one limits
    type, handed to a Worker and, per submission, to the render server (its deadlines)."""

    request_cpu_s: float | None = None  # one scene at REFERENCE_WORK; None: the assignment's case_timeout_s
    total_cpu_s: float | None = SUBMISSION_CPU_S  # all of a submission's requests; None: no such limit
    wall_s: float | None = SUBMISSION_WALL_S  # the backstop for a whole submission; None: no such limit
    memory_mb: int = MEMORY_MB  # the render server's address space
    start_timeout_s: float = START_TIMEOUT_S  # creating the GL context

    def of(self, case_timeout_s: float) -> Budget:
        """This budget for an assignment whose scenes may each take `case_timeout_s`, unless set here."""
        return replace(self, request_cpu_s=self.request_cpu_s or case_timeout_s)

    def request_limit(self, work: float) -> float:
        """The CPU seconds a request that draws `work` pixels x passes may take."""
        return (self.request_cpu_s or REQUEST_CPU_S) * max(1.0, work / REFERENCE_WORK)

    def request_wall_s(self, limit: float) -> float:
        return max(REQUEST_WALL_MIN_S, 30 * limit)
