"""How a helper process (a render server, a batch worker) is started (gl/server.py
`process_context`): forked where the child can start GL, else from a clean interpreter. No GL;
test_isolation.py starts a render server from a process holding 1.9 GB."""

from __future__ import annotations

from shadergrade.gl import server


def test_a_helper_process_is_forked_unless_the_fork_could_not_start_gl(monkeypatch):
    from shadergrade.gl.context import GLContext

    assert server.address_space_mb() > 10  # this process's, read from /proc
    monkeypatch.setattr(GLContext, "_instance", None)  # no EGL context here (a GL test's may be live)
    monkeypatch.setattr(server, "address_space_mb", lambda: 300.0)
    assert server.process_context(2048).get_start_method() == "fork"
    monkeypatch.setattr(server, "address_space_mb", lambda: 1100.0)  # over half the cap
    assert server.process_context(2048).get_start_method() == "forkserver"
    assert server.process_context(4096).get_start_method() == "fork"
    monkeypatch.setattr(server, "address_space_mb", lambda: None)  # unknown: as before
    assert server.process_context(2048).get_start_method() == "fork"
    monkeypatch.setattr(GLContext, "_instance", object())  # a live context: never forked
    monkeypatch.setattr(server, "address_space_mb", lambda: 300.0)
    assert server.process_context(2048).get_start_method() == "forkserver"
