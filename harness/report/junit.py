"""JUnit XML for any CI: a testcase per scene; failures carry the reason, errors file and line."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

from ..results import GradeResult, Status
from . import points
from .words import detail_words, reason_words

_NOT_XML = re.compile("[^\u0009\u000a\u000d\u0020-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def _x(text: str) -> str:
    """Text XML 1.0 can hold: control characters and lone surrogates (a name that is not UTF-8)
    as \\xNN, so the file stays well-formed for every JUnit reader."""
    return _NOT_XML.sub(lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 256 else f"\\u{ord(m.group()):04x}",
                        text)


def to_xml(result: GradeResult) -> str:
    failures = sum(1 for c in result.cases if c.status in (Status.PARTIAL, Status.FAIL))
    errors = sum(1 for c in result.cases if c.status is Status.ERROR)
    skipped = sum(1 for c in result.cases if c.status is Status.HIDDEN)
    suite = ET.Element("testsuite", name=f"shadergrade.{result.assignment}", tests=str(len(result.cases)),
                       failures=str(failures), errors=str(errors), skipped=str(skipped),
                       time=f"{result.elapsed_s:.3f}")
    props = ET.SubElement(suite, "properties")
    for name, value in (("score", f"{result.score:.4f}"), ("points", f"{points(result.points)}"),
                        ("max_points", f"{points(result.max_points)}"), ("passed", str(result.passed).lower())):
        ET.SubElement(props, "property", name=name, value=value)
    located = next((e for e in result.errors if e.line), result.errors[0] if result.errors else None)
    for case in result.cases:
        tc = ET.SubElement(suite, "testcase", classname=f"shadergrade.{result.assignment}", name=case.id,
                           time=f"{case.elapsed_s:.3f}")
        if located is not None and case.status is Status.ERROR:
            tc.set("file", _x(located.file))
            if located.line:
                tc.set("line", str(located.line))
        details = "\n".join(detail_words(case))
        if case.status is Status.HIDDEN:  # the student's view: no status (JUnit's word for it)
            ET.SubElement(tc, "skipped", message=_x(reason_words(case)))
            continue
        if case.status is Status.ERROR:
            body = "\n".join(f"{e.file}:{e.line or ''}: {e.message}" for e in result.errors) or details
            ET.SubElement(tc, "error", message=_x(reason_words(case)), type=case.error_kind or "error").text = _x(body)
        elif case.status is not Status.PASS:
            text = (f"{points(case.points)}/{points(case.max_points)} points, "
                    f"{100 * case.match_fraction:.1f} % of pixels match")
            ET.SubElement(tc, "failure", message=_x(reason_words(case)), type=case.status.label).text = _x(
                text + ("\n" + details if details else ""))
        ET.SubElement(tc, "system-out").text = f"{points(case.points)}/{points(case.max_points)} points"
    ET.indent(suite)
    return ET.tostring(suite, encoding="unicode", xml_declaration=True) + "\n"


def write(result: GradeResult, path: Path) -> None:
    path.write_text(to_xml(result), encoding="utf-8")
