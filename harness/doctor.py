"""`shadergrade doctor`: is headless GL usable, and if not, what to install."""

from __future__ import annotations

import ctypes.util
import platform
import sys

from .errors import GLEnvironmentError
from .resources import mesa_packages


def run(*, software: bool = False) -> int:
    print(f"python      {sys.version.split()[0]} on {platform.platform()}")
    for lib in ("EGL", "GL"):
        found = ctypes.util.find_library(lib)
        print(f"lib{lib:<8} {found or 'NOT FOUND'}")
    try:
        import moderngl

        print(f"moderngl    {getattr(moderngl, '__version__', '?')}")
    except ImportError as exc:
        print(f"moderngl    NOT IMPORTABLE ({exc}): pip install moderngl")
        return 3
    from .gl.context import GLContext

    try:
        gl = GLContext.get(software=software)
    except GLEnvironmentError as exc:
        print(f"EGL context FAILED: {exc.message}")
        print(f"fix:        on Debian/Ubuntu run: sudo apt-get install -y {mesa_packages()}")
        print("            on a machine without a GPU this gives Mesa's llvmpipe, which is all shadergrade needs.")
        return 3
    env = gl.environment()
    for key in ("renderer", "vendor", "gl_version", "mesa_version"):
        print(f"{key:<11} {env[key]}")
    print("ok: shadergrade can render here")
    return 0
