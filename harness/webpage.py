"""Shaders handed in inside a web page or a script: WebGL courses (Angel's textbook, its current
edition) keep them in `<script type="x-shader/x-vertex">` elements of the HTML page, or in
JavaScript template literals passed to `gl.shaderSource` or assigned to a variable.

`shaders_in(name, text)` finds them, each with its stage, its id (the script's `id`, or the
variable's name) and the line of the page it starts on. `as_file_text` pads a shader with the
page's lines before it, so every line number a compiler or the contract reports is the page's
own. Pure: no files, no GL.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from html.parser import HTMLParser

from .glsl import strip_comments
from .safefile import shown

PAGE_EXT = (".html", ".htm", ".xhtml")
SCRIPT_EXT = (".js", ".mjs")


@dataclass(frozen=True)
class Embedded:
    stage: str  # "vertex" | "fragment"
    id: str  # the script element's id, the JavaScript variable's name, or ""
    line: int  # the page's line the shader's text starts on
    text: str
    how: str  # "script" | "template literal"


def stage_of(type_: str, ident: str, text: str) -> str | None:
    """Vertex or fragment, by the element's type, then its id, then what the code writes."""
    for hint in (type_.lower(), ident.lower()):
        if "vert" in hint or re.search(r"(?:^|[^a-z])vs(?:$|[^a-z])|vshader", hint):
            return "vertex"
        if "frag" in hint or re.search(r"(?:^|[^a-z])fs(?:$|[^a-z])|fshader|pixel", hint):
            return "fragment"
    code = strip_comments(text)
    return code_stage(code) if re.search(r"\bvoid\s+main\s*\(", code) else None


def code_stage(code: str) -> str | None:
    """Vertex or fragment by what code (comments left out) writes: gl_Position, or a colour."""
    if re.search(r"\bgl_Position\b", code):
        return "vertex"
    if re.search(r"\bgl_FragColor\b|\bgl_FragData\b|\bout\s+(?:(?:high|medium|low)p\s+)?(?:\w+\s+)?vec4\b", code):
        return "fragment"
    return None


class _Scripts(HTMLParser):
    """The page's <script> elements that hold GLSL: type x-shader/..., or code that reads as a shader."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=False)
        self.found: list[Embedded] = []
        self._open: tuple[str, str] | None = None  # (type, id) of the script being read
        self._start: tuple[int, int] = (1, 0)
        self._parts: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        if tag == "script":
            a = {k.lower(): v or "" for k, v in attrs}
            self._open, self._parts, self._start = (a.get("type", ""), a.get("id", "")), [], (0, 0)

    def handle_data(self, data: str) -> None:
        if self._open is not None:
            if not self._parts:
                self._start = self.getpos()
            self._parts.append(data)

    def handle_endtag(self, tag: str) -> None:
        if tag != "script" or self._open is None:
            return
        type_, ident = self._open
        text = "".join(self._parts)
        self._open = None
        is_js = not type_ or "javascript" in type_.lower() or type_.lower() in ("module", "text/babel")
        if is_js or not text.strip():  # a page's own JavaScript: its template literals are looked at apart
            return
        stage = stage_of(type_, ident, text)
        if stage is not None:
            self.found.append(Embedded(stage, ident, self._start[0], text, "script"))


_TEMPLATE = re.compile(r"`((?:[^`\\]|\\.)*)`", re.S)
_ASSIGNED = re.compile(r"([A-Za-z_$][\w$]*)\s*[:=]\s*(?:String\.raw\s*)?$")


def shaders_in(name: str, text: str) -> list[Embedded]:
    """The shaders a page or a script holds, in the order they come."""
    out: list[Embedded] = []
    lower = name.lower()
    if lower.endswith(PAGE_EXT):
        parser = _Scripts()
        try:
            parser.feed(text)
            parser.close()
        except (AssertionError, ValueError):  # markup no parser makes sense of: what was found so far
            pass
        out += parser.found
    if lower.endswith(PAGE_EXT + SCRIPT_EXT):
        out += _literals(text)
    return out


def _literals(text: str) -> list[Embedded]:
    """GLSL in JavaScript template literals (`...`) without substitutions (${...})."""
    out = []
    for m in _TEMPLATE.finditer(text):
        body = m.group(1)
        if "${" in body or "void" not in body:
            continue
        stage = stage_of("", "", body)
        if stage is None:
            continue
        before = text[max(0, m.start() - 200):m.start()]
        named = _ASSIGNED.search(before.rstrip())
        ident = named.group(1) if named else ""
        stage = stage_of("", ident, body) or stage
        out.append(Embedded(stage, ident, text.count("\n", 0, m.start(1)) + 1, body, "template literal"))
    return out


def as_file_text(e: Embedded) -> str:
    """The shader with blank lines for the page's lines before it: line N of the text is line N
    of the page (a #version after blank lines is still the first thing a compiler reads)."""
    return "\n" * (e.line - 1) + e.text


def choose(found: list[tuple[str, Embedded]], stage: str, wanted: tuple[str, ...]
           ) -> tuple[tuple[str, Embedded] | None, str | None]:
    """The one (file, shader) of `stage` to grade, and a note or why none could be chosen.
    `wanted` are the assignment's names for the stage: an `#id` among them names a script's id;
    the others' stems (phong of phong.vert) pick among several."""
    mine = [(f, e) for f, e in found if e.stage == stage]
    if not mine:
        return None, None
    ids = [w[1:] for w in wanted if w.startswith("#")]
    if ids:
        named = [(f, e) for f, e in mine if e.id in ids]
        mine = named or mine
    for stem in [w.rsplit(".", 1)[0].lower() for w in wanted if not w.startswith("#")]:
        by_stem = [(f, e) for f, e in mine if stem and stem in e.id.lower()]
        if len(mine) > 1 and len(by_stem) == 1:  # the assignment's first name that tells them apart
            mine = by_stem
    if len(mine) > 1:
        listed = ", ".join(f"{_label(e)} in {f} (line {e.line})" for f, e in mine[:6])
        return None, (f"several {stage} shaders ({listed}): keep only the one to grade, or save it as "
                      f"{' or '.join(w for w in wanted if not w.startswith('#'))}")
    f, e = mine[0]
    return (f, e), f"used the {_label(e)} in {f} (line {e.line}) as the {stage} shader"


def _label(e: Embedded) -> str:
    ident = shown(e.id)[:60]  # the student's text, in every output
    if e.how == "script":
        return f'<script id="{ident}">' if ident else "<script>"
    return f"template literal `{ident}`" if ident else "template literal"
