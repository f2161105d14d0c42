"""Helper processes (render servers, batch workers) never outlive the process that started them.

A render server busy in a student's endless loop never reads the end of its pipe, so a parent
that dies (SIGKILL, the OOM killer, a closed terminal) would leave it spinning forever: the kernel
kills it with its parent instead (Linux; elsewhere this is a no-op). Ctrl-C is the parent's to
handle: a helper ignores it, so one key press gives one message and no wall of tracebacks from
every child.
"""

from __future__ import annotations

import ctypes
import signal

_PR_SET_PDEATHSIG = 1


def as_helper() -> None:
    """Call first thing in a helper process."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        # the process's own symbols hold libc's; find_library would run ldconfig (25 ms) on every start
        ctypes.CDLL(None).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # not Linux: the end-of-pipe check still stops an idle one
        pass
