"""One error tree for tool faults.

Student faults (compile errors, contract violations, NaNs, timeouts) are *results*, never
exceptions. These exceptions are for what the person running the tool must fix: bad YAML, an
unreadable submission, no GL. Each carries the exit code the CLI returns and a message that says
what to do.
"""

from __future__ import annotations

import errno


class HarnessError(Exception):
    """Base of every error the tool raises on purpose."""

    exit_code = 2

    def __init__(self, message: str, *, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint

    def __str__(self) -> str:
        return self.message if not self.hint else f"{self.message}\n  hint: {self.hint}"


class InputError(HarnessError):
    """Something the user handed us cannot be used (exit code 2)."""


class SceneError(InputError):
    """A scene or assignment YAML file is invalid; the message names file, key and line."""


class SubmissionError(InputError):
    """The submission folder or archive cannot be read at all."""


class OutputError(HarnessError):
    """A result, picture or report cannot be written: a missing or read-only folder, a full disk."""


class GLEnvironmentError(HarnessError):
    """No usable OpenGL: EGL or Mesa is missing or broken (exit code 3)."""

    exit_code = 3


class DriverLimitError(GLEnvironmentError):
    """The student's shader needs a newer GLSL than the grading machine's driver compiles: the
    machine's limit, never the student's error (exit code 3)."""


# what a write that fails for want of disk says (a full disk, a file too big, a quota, the device):
# the machine's fault, where EACCES or ENOENT would be the user's paths
MACHINE_ERRNOS = frozenset({errno.ENOSPC, errno.EFBIG, errno.EDQUOT, errno.EIO})


class MachineError(HarnessError):
    """The machine failed, not the submission: a full disk while unpacking or writing, a render
    process killed from outside. Never a student's grade: the student is left ungraded, and the
    run says to retry (`--resume`) (exit code 3)."""

    exit_code = 3
