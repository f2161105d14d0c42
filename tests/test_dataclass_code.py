"""The compiled methods of our data classes, kept beside the bytecode (harness/dataclass_code.py):
a class made with kept methods behaves as one whose methods were compiled anew; a damaged or
foreign file only means compiling; nothing is written where Python writes no bytecode; and the
texts are the same in every process, so a second start compiles none of them."""

from __future__ import annotations

import dataclasses
import marshal
import os
import subprocess
import sys
import textwrap
from importlib.util import MAGIC_NUMBER
from pathlib import Path

import pytest

from shadergrade import dataclass_code

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def kept(tmp_path, monkeypatch):
    """The module's state for a file in tmp_path, as if this process had just started."""
    target = tmp_path / "pycache" / "dataclass-methods.marshal"
    monkeypatch.setattr(dataclass_code, "path", lambda: str(target))
    monkeypatch.setattr(dataclass_code, "_known", {})
    monkeypatch.setattr(dataclass_code, "_used", {})
    monkeypatch.setattr(dataclass_code, "_fresh", False)
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    assert getattr(dataclasses, "exec", None) is dataclass_code._exec  # the package installed it
    return target


def restart() -> None:
    """What a new process does: the file loaded afresh, nothing used yet."""
    dataclass_code._known.clear()
    dataclass_code._used.clear()
    dataclass_code._fresh = False
    del dataclasses.exec
    dataclass_code.install()


def make_classes():
    """Frozen and plain data classes with every kind of method and field dataclasses writes."""

    @dataclasses.dataclass(frozen=True)
    class Point:
        x: float
        y: float = 0.0
        tags: tuple[str, ...] = ()
        extra: list[int] = dataclasses.field(default_factory=list, compare=False)

    @dataclasses.dataclass(order=True)
    class Plain:
        name: str
        weight: int = dataclasses.field(default=1, repr=False)

    return Point, Plain


def behaviour(Point, Plain) -> list[object]:  # noqa: N803 - the classes
    p, q = Point(1.0, tags=("a",)), Point(1.0, tags=("a",), extra=[3])
    out: list[object] = [repr(p), p == q, hash(p) == hash(q), p == Point(2.0), p.extra, q.extra]
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.x = 3.0  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        del p.y
    with pytest.raises(TypeError):
        Point()
    a, b = Plain("a", 5), Plain("b")
    a.weight = 7
    out += [repr(a), a < b, sorted([b, a]) == [a, b], a.weight, b.weight, dataclasses.replace(p, y=4.0).y]
    return out


def test_classes_made_with_kept_methods_behave_as_classes_compiled_anew(kept):
    first = behaviour(*make_classes())
    assert dataclass_code._fresh  # a first start compiles what it makes
    compiled = len(dataclass_code._used)
    assert compiled >= 8
    dataclass_code.save()
    assert kept.is_file()
    restart()
    assert len(dataclass_code._known) == compiled
    assert behaviour(*make_classes()) == first
    assert not dataclass_code._fresh  # every method came from the file: nothing compiled
    assert set(dataclass_code._used) <= set(dataclass_code._known)


def test_each_kept_method_is_the_code_its_text_compiles_to(kept, monkeypatch):
    """What the file holds under a method's text is what compiling that text gives (and what
    exec(text) would have run: the same file name)."""
    texts: list[str] = []

    def recording(source, filename, mode):  # the module's compile, seen from outside
        texts.append(source)
        return compile(source, filename, mode)

    monkeypatch.setattr(dataclass_code, "compile", recording, raising=False)
    make_classes()
    dataclass_code.save()
    monkeypatch.delattr(dataclass_code, "compile")
    restart()
    assert len(texts) == len(dataclass_code._known) >= 8
    for text in texts:
        code = dataclass_code._known[text]
        assert code == compile(text, "<string>", "exec")
        assert code.co_filename == "<string>"


@pytest.mark.parametrize("damage", ["truncated", "garbage", "other magic", "not a table", "not code", "empty"])
def test_a_damaged_or_foreign_file_means_compiling_as_before(kept, damage):
    first = behaviour(*make_classes())
    dataclass_code.save()
    data = kept.read_bytes()
    kept.write_bytes({"truncated": data[: len(data) // 2], "garbage": os.urandom(4096),
                      "other magic": marshal.dumps((b"\0\0\r\n", marshal.loads(data)[1])),
                      "not a table": marshal.dumps((MAGIC_NUMBER, [1, 2])),
                      "not code": marshal.dumps((MAGIC_NUMBER, {text: 5 for text in dataclass_code._used})),
                      "empty": b""}[damage])
    restart()
    assert dataclass_code._known == {}
    assert behaviour(*make_classes()) == first
    assert dataclass_code._fresh
    dataclass_code.save()  # and the file is whole again
    restart()
    assert len(dataclass_code._known) >= 8


def test_nothing_is_written_where_python_writes_no_bytecode(kept, monkeypatch):
    monkeypatch.setattr(sys, "dont_write_bytecode", True)
    make_classes()
    dataclass_code.save()
    assert not kept.parent.exists()


def test_a_place_that_cannot_be_written_is_no_error(kept):
    """A read-only install (here: a file where the folder would be, which stops root too)."""
    kept.parent.write_text("not a folder")
    make_classes()
    dataclass_code.save()  # no exception: compiled again on the next start
    assert kept.parent.read_text() == "not a folder"
    assert dataclass_code._fresh


def test_a_file_past_its_size_keeps_only_what_is_used(kept, monkeypatch):
    monkeypatch.setattr(dataclass_code, "MAX_ENTRIES", 4)
    dataclass_code._known.update({f"x = {i}": compile(f"x = {i}", "<string>", "exec") for i in range(10)})
    make_classes()
    dataclass_code.save()
    table = marshal.loads(kept.read_bytes())[1]
    assert set(table) == set(dataclass_code._used)


GRADES_MODULES = textwrap.dedent("""
    from shadergrade import dataclass_code
    import shadergrade.assignment, shadergrade.grading.run, shadergrade.grading.worker, shadergrade.cli
    import shadergrade.report.json_report, shadergrade.gl.context, shadergrade.batch.run
    fresh = sum(d not in dataclass_code._known for d in dataclass_code._used)
    print(len(dataclass_code._used), fresh)
    dataclass_code.save()
""")


def started(tmp_path: Path, script: str, **env: str) -> tuple[int, ...]:
    """A fresh interpreter running `script` with its bytecode in tmp_path/pyc: the numbers it prints."""
    base = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    out = subprocess.run([sys.executable, "-c", script], env={**base, "PYTHONPYCACHEPREFIX": str(tmp_path / "pyc"),
                                                              **env},
                         cwd=ROOT, capture_output=True, text=True, check=True, timeout=120)
    return tuple(int(x) for x in out.stdout.split())


@pytest.mark.subprocess
def test_a_second_start_compiles_none_of_a_grades_methods(tmp_path):
    """The methods' texts are the same in every process (whatever its hash seed), so the file one
    start writes holds everything the next one makes: the package's data classes come compiled."""
    used, fresh = started(tmp_path, GRADES_MODULES, PYTHONHASHSEED="1")
    assert used > 300 and fresh == used  # the first start compiled every method it made
    assert started(tmp_path, GRADES_MODULES, PYTHONHASHSEED="2") == (used, 0)
    assert len(list((tmp_path / "pyc").rglob("dataclass-methods.*.marshal"))) == 1


@pytest.mark.subprocess
def test_the_set_up_keeps_every_method_even_where_no_bytecode_is_written(tmp_path):
    """.ci/setup.sh and the Gradescope image run main() once: afterwards a process that may not
    write bytecode (PYTHONDONTWRITEBYTECODE) compiles none of a grade's methods, and writes nothing."""
    no_bytecode = {"PYTHONDONTWRITEBYTECODE": "1"}
    used, fresh = started(tmp_path, GRADES_MODULES, **no_bytecode)
    assert fresh == used > 300 and not list((tmp_path / "pyc").rglob("dataclass-methods.*"))  # nothing kept
    started(tmp_path, "from shadergrade import dataclass_code; dataclass_code.main()", **no_bytecode)
    assert started(tmp_path, GRADES_MODULES, **no_bytecode) == (used, 0)
    setup = (ROOT / ".ci" / "setup.sh").read_text()
    from shadergrade.gradescope_build import SETUP

    for script in (setup, SETUP):
        assert "dataclass_code.main()" in script
    assert "compileall -q harness" in setup
