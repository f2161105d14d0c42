"""The wheel `gradescope build` and `classroom build` ship: built from the source tree, or the
installed distribution packed again after a plain `pip install shadergrade` (no source tree).

A wheel is a zip of the installed files plus a .dist-info whose RECORD lists every file with its
sha256 (urlsafe base64, no padding) and size (PEP 376, PEP 427). What pip added at install time
is left out (INSTALLER, REQUESTED, direct_url.json, the RECORD it wrote, byte code, the console
script it generated from entry_points.txt), so the wheel installs as the original did.
"""

from __future__ import annotations

import base64
import hashlib
import subprocess
import sys
import zipfile
from importlib import metadata
from pathlib import Path

from .errors import InputError

_ADDED_BY_PIP = {"INSTALLER", "REQUESTED", "direct_url.json", "RECORD"}


def _ours() -> metadata.Distribution:
    """The distribution this very package was installed from (another shadergrade may be on the path)."""
    here = Path(__file__).resolve().parent
    for dist in metadata.distributions(name="shadergrade"):
        init = Path(str(dist.locate_file("shadergrade/__init__.py"))).resolve()
        if init.parent == here:
            return dist
    raise InputError("cannot find the files shadergrade was installed from",
                     hint="pass --wheel PATH (e.g. from `pip download --no-deps shadergrade`)")


def pack_installed(workdir: Path) -> Path:
    dist = _ours()
    files = []
    for f in dist.files or ():
        parts = f.parts
        if ".." in parts or "__pycache__" in parts or f.suffix == ".pyc":
            continue  # the console script pip wrote into bin/, byte code
        if parts[0].endswith(".dist-info") and f.name in _ADDED_BY_PIP:
            continue
        files.append(f)
    if not any(f.parts[0] == "shadergrade" for f in files):
        raise InputError("shadergrade's installed files are not where its record says (an editable install?)",
                         hint="run it from the source tree, or pass --wheel PATH")
    name, version = dist.metadata["Name"], dist.version
    info = f"{name}-{version}.dist-info"
    path = workdir / f"{name}-{version}-py3-none-any.whl"
    record = []
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(files, key=lambda f: (f.parts[0].endswith(".dist-info"), str(f))):  # dist-info last
            data = Path(str(dist.locate_file(f))).read_bytes()
            arcname = "/".join(f.parts)
            z.writestr(zipfile.ZipInfo(arcname, date_time=(1980, 1, 1, 0, 0, 0)), data, zipfile.ZIP_DEFLATED)
            digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            record.append(f"{arcname},sha256={digest},{len(data)}")
        record.append(f"{info}/RECORD,,")
        z.writestr(zipfile.ZipInfo(f"{info}/RECORD", date_time=(1980, 1, 1, 0, 0, 0)), "\n".join(record) + "\n")
    return path


def shipped_wheel(given: Path | None, workdir: Path) -> Path:
    """The wheel to ship (`gradescope build`, `classroom build`): the one given; built from the source
    tree (a checkout); or, for a plain `pip install`, the installed distribution packed again."""
    if given is not None:
        if not given.is_file() or not given.name.endswith(".whl"):
            raise InputError(f"{given}: not a wheel file")
        return given
    source = Path(__file__).resolve().parent.parent
    if (source / "pyproject.toml").is_file() and (source / "hatch_build.py").is_file():
        subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(workdir), str(source)],
                       check=True)
        return next(workdir.glob("shadergrade-*.whl"))
    return pack_installed(workdir)
