"""The package's names: `shadergrade`, and `harness`, its old name, an alias until 0.3.

The wheel installs the package as `shadergrade/` only, because an unrelated distribution on
PyPI is called `harness` and two packages in one folder overwrite each other's files. A .pth
line (written by hatch_build.py) runs `install()` at start-up, which adds an import finder that
makes `harness` and `harness.x` the very module objects `shadergrade` and `shadergrade.x` (one
Status enum, one cache, not copies). Where another `harness` is on sys.path, that one keeps the
name and the alias steps aside.

In an editable install the folder keeps its name, `harness/` (the layout fixes it, and hatch
cannot rename a folder in dev mode): `install(folder)` also makes `shadergrade` that folder, and
`harness` read from the source tree is the alias too.

The package's own modules import each other relatively, so they work under either name (and
from a source tree that was never installed, as `harness`); this file uses the standard library
only, since it runs before anything else.
"""

from __future__ import annotations

import importlib
import importlib.machinery
import os
import sys

TYPE_CHECKING = False  # not typing's: it costs 9 ms, and this runs in every start-up of the environment
if TYPE_CHECKING:
    from collections.abc import Sequence
    from types import CodeType, ModuleType

NAME, OLD = "shadergrade", "harness"


class _Names:  # a meta path finder and its loader (duck-typed: importlib.abc costs 25 ms to import)
    """First on sys.meta_path, so that `harness.x` is never found again by path (which would
    run a second copy of the module); `harness` itself yields to another one on sys.path."""

    def __init__(self, folder: str | None) -> None:
        self.folder = folder  # the package's source folder (editable install), or None

    def find_spec(self, fullname: str, path: Sequence[str] | None = None,
                  target: ModuleType | None = None) -> importlib.machinery.ModuleSpec | None:
        if fullname != NAME and fullname != OLD and not fullname.startswith(OLD + "."):
            return None  # every other import of the process: as fast as can be
        import importlib.util

        if fullname == NAME:
            if self.folder is None or _regular(NAME):
                return None  # installed (a wheel on PYTHONPATH wins over this checkout, as a path would)
            return importlib.util.spec_from_file_location(NAME, os.path.join(self.folder, "__init__.py"),
                                                          submodule_search_locations=[self.folder])
        if fullname == OLD:
            other = _regular(OLD)
            if other is not None and not self._ours(other):
                return None  # an unrelated `harness` is installed: it keeps its name
        elif not fullname.startswith(OLD + ".") or sys.modules.get(OLD) is not sys.modules.get(NAME):
            return None  # not ours, or another distribution's `harness` is the one imported
        real = importlib.util.find_spec(NAME + fullname[len(OLD):])
        if real is None:
            return None
        package = real.submodule_search_locations is not None
        return importlib.machinery.ModuleSpec(fullname, self, is_package=package)  # type: ignore[arg-type]

    def _ours(self, spec: importlib.machinery.ModuleSpec) -> bool:
        places = list(spec.submodule_search_locations or ())
        return self.folder is not None and any(os.path.samefile(p, self.folder) for p in places if os.path.isdir(p))

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType:
        if spec.name == OLD:
            import warnings

            warnings.warn(f"`{OLD}` is the old name of `{NAME}`: import `{NAME}` (the alias goes in 0.3)",
                          DeprecationWarning, stacklevel=2)
        real = importlib.import_module(NAME + spec.name[len(OLD):])
        spec.loader_state = real.__spec__  # the import system is about to set the alias's on it
        return real

    def exec_module(self, module: ModuleType) -> None:
        # the module is the real one, already run: give it back its own __spec__ (which
        # importlib.resources, reload and multiprocessing read)
        alias = module.__spec__
        if alias is not None and isinstance(alias.loader_state, importlib.machinery.ModuleSpec):
            module.__spec__ = alias.loader_state

    def get_code(self, fullname: str) -> CodeType | None:
        """For `python -m harness`: runpy runs the real `__main__`'s code."""
        import importlib.util

        real = importlib.util.find_spec(NAME + fullname[len(OLD):])
        get_code = getattr(real.loader, "get_code", None) if real is not None else None
        return get_code(real.name) if get_code is not None and real is not None else None


def _regular(name: str) -> importlib.machinery.ModuleSpec | None:
    """The module or package `name` on sys.path; a bare folder of that name (a namespace package,
    such as an output folder called `shadergrade/`) does not count: a package beats it."""
    spec = importlib.machinery.PathFinder.find_spec(name)
    return spec if spec is not None and spec.origin is not None else None


def install(folder: str | None = None) -> None:
    """Answer to both names (once per process); `folder`: the source folder of an editable install."""
    if not any(isinstance(f, _Names) for f in sys.meta_path):
        sys.meta_path.insert(0, _Names(folder))
