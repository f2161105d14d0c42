"""The methods `dataclasses` writes for our data classes, compiled once and kept with our bytecode.

On Python 3.11 and 3.12, `@dataclass` compiles each method it writes (`__init__`, `__repr__`,
`__eq__`, `__hash__`, a frozen class's `__setattr__` and `__delattr__`) from source text, every
time a process starts: a grade defines about 100 classes, some 660 methods, and compiling them
took 50-80 ms of its half second (and again in every batch worker). A method's text depends only
on its class's fields, the same in every process, so the compiled code is kept, by its text, in
one marshal file beside this package's bytecode: importlib's own place for it, which the
interpreter already trusts with the code it runs (whoever can write there can replace the .pyc
files). `dataclasses` is given an `exec` that takes the code from there before compiling the
text; the code it runs is what compiling that text gives, and a missing, stale, foreign or
unreadable file only means compiling as before. A process writes nothing where Python writes
no bytecode (PYTHONDONTWRITEBYTECODE, -B); the set-up writes it there too (`main`, as compileall
writes bytecode).
"""

from __future__ import annotations

import atexit
import builtins
import dataclasses
import marshal
import os
import sys
from importlib.util import MAGIC_NUMBER, cache_from_source
from types import CodeType
from typing import Any

MAX_ENTRIES = 4096  # a file that grew past this (edited classes' old methods) keeps only what is used

_known: dict[str, Any] = {}  # a method's text -> its code object, as loaded
_used: dict[str, Any] = {}  # the methods this process made, compiled here or taken from the file
_fresh = False  # compiled here: the file lacks some
_registered = False


def path() -> str:
    """Where the compiled methods are kept: beside this module's bytecode, for this interpreter."""
    pyc = cache_from_source(__file__)
    return os.path.join(os.path.dirname(pyc), f"dataclass-methods.{sys.implementation.cache_tag}.marshal")


def _exec(source: Any, globals: dict[str, Any] | None = None, locals: dict[str, Any] | None = None) -> None:
    """`exec`, with the code for a text compiled before taken from the file."""
    global _fresh
    if isinstance(source, str):
        code = _known.get(source)
        if code is None:
            code = compile(source, "<string>", "exec")  # what exec(str) compiles
            _fresh = True
        _used[source] = code
        source = code
    builtins.exec(source, vars(dataclasses) if globals is None else globals, locals)  # as if called there


def install() -> None:
    """Load the kept methods and let `dataclasses` use them (once per process)."""
    global _registered
    if getattr(dataclasses, "exec", None) is _exec:
        return
    if "exec" in vars(dataclasses):  # someone else's: leave it be
        return
    try:
        with open(path(), "rb") as f:
            magic, table = marshal.loads(f.read())  # marshal.load(f) reads in small pieces: 6x slower
        if magic == MAGIC_NUMBER and isinstance(table, dict):
            _known.update((k, v) for k, v in table.items() if isinstance(k, str) and isinstance(v, CodeType))
    except Exception:  # absent, truncated, another Python's: compile as before
        pass
    dataclasses.exec = _exec  # type: ignore[attr-defined]  # a module global shadows the builtin
    if not _registered:
        atexit.register(save)  # cli.run, which ends with os._exit, saves itself
        _registered = True


def save(*, force: bool = False) -> None:
    """Write the file anew when this process compiled methods it lacked (atomically: processes that
    start together each write a whole file, and the last one stays). `force`: even where Python
    writes no bytecode, as compileall writes it (`main`)."""
    global _fresh
    if not _fresh or (sys.dont_write_bytecode and not force):
        return
    table = {**_known, **_used} if len(_known) + len(_used) <= MAX_ENTRIES else dict(_used)
    try:
        target = path()
    except NotImplementedError:  # an interpreter without bytecode caching
        return
    temporary = f"{target}.{os.getpid()}.tmp"
    try:
        os.makedirs(os.path.dirname(target), exist_ok=True)
        with open(temporary, "wb") as f:
            f.write(marshal.dumps((MAGIC_NUMBER, table)))
        os.replace(temporary, target)
        _known.update(table)
        _fresh = False
    except (OSError, ValueError):  # a read-only install: compile on every start, as before
        try:
            os.unlink(temporary)
        except OSError:
            pass


def main() -> None:
    """What a set-up runs once after compileall (.ci/setup.sh, the Gradescope image's): make every
    data class of the package and keep their methods, even where Python writes no bytecode
    (PYTHONDONTWRITEBYTECODE), so that every later process starts with them compiled."""
    import importlib
    import pkgutil

    package = __name__.rpartition(".")[0]
    for module in pkgutil.walk_packages(sys.modules[package].__path__, package + "."):
        if not module.name.endswith(".__main__"):
            importlib.import_module(module.name)
    save(force=True)

