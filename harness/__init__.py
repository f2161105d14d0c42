"""shadergrade: grade GLSL lighting shaders against reference renders."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("shadergrade")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0+unknown"

__all__ = ["__version__"]
