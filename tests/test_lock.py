"""One writer per output folder (batch/lock.py): a second writer is refused while the first is
there, and a writer that is gone is no obstacle once the helpers it forked, which share its lock,
have died with it (a batch killed with SIGKILL, then resumed at once)."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

from conftest import ROOT
from shadergrade.batch.lock import lock
from shadergrade.errors import OutputError

pytestmark = pytest.mark.subprocess

HOLD = """
import os, sys, time
from pathlib import Path
from shadergrade.batch.lock import lock
with lock(Path(sys.argv[1])):
    if os.fork() == 0:  # a helper, holding the lock {helper} s after its parent is gone
        time.sleep({helper})
        os._exit(0)
    print(os.getpid(), flush=True)
    time.sleep({parent})
    os._exit(0)
"""


def test_a_lock_whose_writer_is_gone_is_waited_for_until_its_helpers_are_gone_too(tmp_path):
    subprocess.run([sys.executable, "-c", HOLD.format(helper=1.0, parent=0), str(tmp_path)], cwd=ROOT, check=True)
    t0 = time.monotonic()
    with lock(tmp_path):  # the writer is gone; its helper lets go a moment later
        waited = time.monotonic() - t0
    assert 0.2 < waited < 5, waited


def test_a_writer_that_is_there_is_never_waited_for(tmp_path):
    proc = subprocess.Popen([sys.executable, "-c", HOLD.format(helper=0, parent=30), str(tmp_path)], cwd=ROOT,
                            stdout=subprocess.PIPE, text=True)
    try:
        pid = proc.stdout.readline().strip()
        t0 = time.monotonic()
        with pytest.raises(OutputError, match=f"another shadergrade run \\(process {pid}\\) is writing"):
            with lock(tmp_path):
                pass
        assert time.monotonic() - t0 < 1  # refused at once
    finally:
        proc.kill()
        proc.communicate()
