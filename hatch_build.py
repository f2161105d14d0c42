"""Hatch build hook: the package answers to `shadergrade` and, for one more release, `harness`.

The wheel renames the folder harness/ to shadergrade/ (`sources` in pyproject.toml). This hook
adds the finder module (harness/_names.py, as `_shadergrade_names`) and a .pth line that installs
it at start-up: the old name's alias in a wheel; in an editable install, where hatch keeps the
folder's name, the new name too (the .pth holds this checkout's folder).
"""

from __future__ import annotations

import os
import shutil
import tempfile
from typing import Any

from hatchling.builders.hooks.plugin.interface import BuildHookInterface


class NamesHook(BuildHookInterface):
    PLUGIN_NAME = "custom"

    def initialize(self, version: str, build_data: dict[str, Any]) -> None:
        folder = os.path.join(self.root, "harness")
        self._tmp = tempfile.mkdtemp(prefix="shadergrade-build-")
        pth = os.path.join(self._tmp, "names.pth")
        call = f"install({folder!r})" if version == "editable" else "install()"
        with open(pth, "w", encoding="utf-8") as fh:
            fh.write(f"import _shadergrade_names; _shadergrade_names.{call}\n")
        files = build_data["force_include_editable" if version == "editable" else "force_include"]
        files[os.path.join(folder, "_names.py")] = "_shadergrade_names.py"
        files[pth] = "_shadergrade_names.pth"

    def finalize(self, version: str, build_data: dict[str, Any], artifact_path: str) -> None:
        shutil.rmtree(self._tmp, ignore_errors=True)
