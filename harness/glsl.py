"""GLSL source text: decoding untrusted bytes, reading declarations, mapping driver logs back.

No GL here. The renderer hands us the driver's log; we turn it into (file, line, message) as the
student sees their own file.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import lru_cache

from .limits import MAX_SOURCE_BYTES


@dataclass(frozen=True)
class ShaderSource:
    """One stage of a submission, decoded and checked."""

    stage: str  # "vertex" | "fragment"
    file: str  # the name the student gave it, for messages
    text: str
    notes: tuple[str, ...] = ()  # harmless oddities worth telling the student (encoding)
    header: str = ""  # lines the driver gets before the text (an implied `#version 100`), never the student's


@dataclass(frozen=True)
class SourceProblem:
    """A problem located in a student's file (compile, link or contract)."""

    file: str
    line: int | None
    message: str
    kind: str  # "compile" | "link" | "contract" | "input"


def decode_source(data: bytes, *, file: str, stage: str, size: int | None = None) -> ShaderSource | SourceProblem:
    """Turn raw bytes from a submission into source text, or say why we cannot.

    `size` is the file's real size when only its first bytes were read.
    """
    size = max(len(data), size or 0)  # what was read counts, whatever stat said
    if size > MAX_SOURCE_BYTES:
        return SourceProblem(
            file, None,
            f"{file} is {size / 1024 / 1024:.1f} MB; a shader should be a few KB "
            f"(limit {MAX_SOURCE_BYTES // 1024} KB). Did you submit the wrong file?",
            "input",
        )
    if not data.strip():
        return SourceProblem(file, None, f"{file} is empty: write your {stage} shader in it.", "input")
    wide = _wide_encoding(data)
    if wide:
        return SourceProblem(file, None, f"{file} is saved as {wide}, which the GL compiler cannot read; save it "
                             "as UTF-8 (in most editors: Save As, Encoding: UTF-8).", "input")
    if b"\x00" in data:
        return SourceProblem(file, None, f"{file} contains binary data (NUL bytes), not GLSL text.", "input")
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    notes: tuple[str, ...] = ()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        # Often a Latin-1 accent in a comment; latin-1 decodes anything, the ASCII check decides.
        line = data[: exc.start].count(b"\n") + 1
        text = data.decode("latin-1")
        notes = (f"{file} is not UTF-8 (byte 0x{data[exc.start]:02x} on line {line}); save it as UTF-8.",)
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    code = strip_comments(text)
    if not code.isascii():  # the compiler's error, at its line: a typo the student fixes, graded as one
        at = next(i for i, c in enumerate(code) if not c.isascii())
        n = code.count("\n", 0, at) + 1
        return SourceProblem(file, n, f"{non_ascii(code[at])} outside comments; GLSL code is plain ASCII"
                             + (" (and the file is not UTF-8 text)" if notes else "") + ".", "compile")
    if "line" in text and line_directives(text):
        notes += (f"{file}: `#line` directives are ignored, so that errors point at your own lines.",)
    control = re.search(r"[\x00-\x08\x0b\x0e-\x1f\x7f]", strip_comments(text))
    if control:  # an escape sequence would reach the terminal through the compiler's messages
        n = text.count("\n", 0, control.start()) + 1
        return SourceProblem(file, n, f"line {n} of {file} has a control character (0x{ord(control.group()):02x}); "
                             "GLSL code is plain text.", "input")
    return ShaderSource(stage=stage, file=file, text=text, notes=notes)


# what a word processor, a PDF or a web page puts where a student meant an ASCII character
_LOOKALIKES = {"\u2212": "-", "\u2013": "-", "\u2014": "-", "\u2010": "-", "\u2011": "-", "\u00a0": " ",
               "\u2009": " ", "\u200b": "nothing", "\ufeff": "nothing", "\u2018": "'", "\u2019": "'",
               "\u201c": '"', "\u201d": '"', "\u00d7": "*", "\u2217": "*", "\u2044": "/", "\u2215": "/"}


def non_ascii(c: str) -> str:
    """A character GLSL cannot read, named: shown itself only when it is a visible letter, digit,
    mark of punctuation or symbol (never a control, format or space character, which would
    garble a terminal or hide), with the ASCII one it stands for where it is a lookalike."""
    import unicodedata

    name = unicodedata.name(c, "an unnamed character")
    shown = f"`{c}` " if unicodedata.category(c)[0] in "LNPS" else ""
    plain = _LOOKALIKES.get(c)
    instead = "" if plain is None else (" (delete it)" if plain == "nothing" else
                                        f" (type `{plain}` instead)" if plain != " " else " (type a space instead)")
    return f"{shown}(U+{ord(c):04X} {name}){instead}"


_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_NAME = re.compile(r"[A-Za-z_]\w*")
# Every directive line_directives finds starts so: `#`, spaces or line continuations, then `line` or
# a block comment (which may hide anything). Most shaders have no such text, and one search
# (linear: a run of spaces ends at the next `#`) spares them the scan (5 ms for the 9 kB lighting.glsl).
_MAYBE_LINE = re.compile(r"#(?:[ \t\f\v]|\\\n)*(?:line(?!\w)|/\*)")


def line_directives(text: str) -> list[tuple[int, int]]:
    """The (start, end) of every `#line` directive in `text`, as the preprocessor reads them:
    comments are white space and a backslash-newline joins two lines, so `#/**/line 1`,
    `# \\` + newline + `line 1` and `#line` after a comment are all one. A directive would
    renumber the driver's lines, and so move an error the student is told of."""
    return _scanned_line_directives(text) if _MAYBE_LINE.search(text) else []


def _scanned_line_directives(text: str) -> list[tuple[int, int]]:
    """line_directives, scanning every character."""
    out: list[tuple[int, int]] = []
    i, n, fresh = 0, len(text), True  # fresh: nothing but white space since the line began

    def skipped(j: int) -> int | None:  # past a line continuation or a block comment at j, if one is there
        if text.startswith("\\\n", j):
            return j + 2
        if text.startswith("/*", j):
            end = text.find("*/", j + 2)
            return n if end < 0 else end + 2
        return None

    def gap(j: int) -> int:  # past white space, comments and line continuations (never a newline)
        while j < n:
            if (k := skipped(j)) is not None:
                j = k
            elif text.startswith("//", j):
                return j if (end := text.find("\n", j)) < 0 else end  # the rest of the line
            elif text[j] in " \t\f\v":
                j += 1
            else:
                return j
        return j

    def line_end(j: int) -> int:  # the newline that ends a directive: not escaped, not in a comment
        while j < n:
            if (k := skipped(j)) is not None:
                j = k
            elif text[j] == "\n":
                return j
            else:
                j += 1
        return n

    while i < n:
        j = gap(i)
        if j > i:
            i = j
            continue
        c = text[i]
        if c == "\n":
            fresh, i = True, i + 1
        elif c == "#" and fresh:
            name = _NAME.match(text, gap(i + 1))
            end = line_end(i + 1)
            if name is not None and name.group() == "line":
                out.append((i, end))
            fresh, i = False, end
        else:
            fresh, i = False, i + 1
    return out


def _without_line_directives(text: str) -> str:
    """`text` with every `#line` directive blanked, each newline kept (lines stay where they are)."""
    spans = line_directives(text)
    if not spans:
        return text
    parts, at = [], 0
    for start, end in spans:
        parts += [text[at:start], re.sub(r"[^\n]", " ", text[start:end])]
        at = end
    return "".join(parts) + text[at:]


def _wide_encoding(data: bytes) -> str | None:
    """"UTF-16" or "UTF-32" for text saved in one (a BOM, or the zero bytes of ASCII in it)."""
    if data.startswith((b"\xff\xfe\x00\x00", b"\x00\x00\xfe\xff")):
        return "UTF-32"
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        return "UTF-16"
    head = data[:400]
    head = head[:len(head) // 4 * 4]
    if b"\x00" not in head:  # ASCII in a wide encoding puts zero bytes here: a file without (UTF-8) is neither
        return None

    def text(chars: bytes) -> bool:
        return bool(chars) and sum(32 <= c < 127 or c in (9, 10, 13) for c in chars) >= 0.9 * len(chars)

    if len(head) < 8:
        return None
    for width in (4, 2):  # ASCII spread over `width` bytes a character, either byte order
        for at in (0, width - 1):
            others = bytes(b for i, b in enumerate(head) if i % width != at)
            if not any(others) and text(head[at::width]):
                return f"UTF-{8 * width}"
    return None


DIRECTIVE = re.compile(r"^\s*#\s*(\w+)\s*(.*?)\s*$")


def _truth(expr: str, defines: dict[str, str], strict: bool) -> bool:
    """An `#if` condition: numbers and `#define`d names, `defined(X)`, `!`, `&&` and `||` (no brackets
    beyond defined's). An unknown name is 0, as the preprocessor reads it; `strict` (our own
    reference shaders) makes it an error, as it is sure to be a typo there."""
    expr = expr.strip()
    if "||" in expr:
        return any(_truth(part, defines, strict) for part in expr.split("||"))
    if "&&" in expr:
        return all(_truth(part, defines, strict) for part in expr.split("&&"))
    m = re.fullmatch(r"defined\s*\(\s*(\w+)\s*\)|defined\s+(\w+)", expr)
    if m:
        return (m.group(1) or m.group(2)) in defines
    if expr.startswith("!"):
        return not _truth(expr[1:], defines, strict)
    value = defines.get(expr, expr)
    try:
        return int(value) != 0
    except ValueError:
        if strict:
            raise ValueError(f"cannot evaluate `#if {expr}` in a reference shader") from None
        return False


def resolve_conditionals(text: str, *, strict: bool = False) -> str:
    """The lines a GLSL preprocessor keeps: `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif` resolved
    with the text's own `#define`s; the lines left out (and those directives) become empty lines, so
    line numbers stay. Other directives (`#version`, `#define`, ...) stay where they are live."""
    defines: dict[str, str] = {}
    live: list[bool] = []  # per open conditional: is its current branch live
    done: list[bool] = []  # per open conditional: has one of its branches been live
    out: list[str] = []
    for line in text.split("\n"):
        m = DIRECTIVE.match(line)
        word, rest = (m.group(1), m.group(2)) if m else ("", "")
        outer = all(live)
        if word in ("if", "ifdef", "ifndef"):
            cond = outer and (_truth(rest, defines, strict) if word == "if" else
                              (rest in defines) == (word == "ifdef"))
            live.append(cond)
            done.append(cond)
        elif word == "elif" and live:
            live.pop()
            cond = all(live) and not done[-1] and _truth(rest, defines, strict)
            live.append(cond)
            done[-1] = done[-1] or cond
        elif word == "else" and live:
            live.pop()
            live.append(all(live) and not done[-1])
            done[-1] = True
        elif word == "endif" and live:
            live.pop()
            done.pop()
        else:
            if outer and word == "define":
                name, _, value = rest.partition(" ")
                defines[name] = value.strip() or "1"
            out.append(line if outer else "")
            continue
        out.append("")
    return "\n".join(out)


def strip_comments(text: str) -> str:
    """Blank out comments but keep every newline, so line numbers stay true."""
    return _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


_ES = re.compile(r"^\s*#\s*version\s+(?:100\b|\d+\s+es\b)", re.M)
_LOW_PRECISION = re.compile(r"//[^\n]*|/\*.*?\*/|\b(lowp|mediump)\b", re.S)  # comments kept as they are


def driver_text(source: ShaderSource) -> str:
    """What we hand the driver: comments blanked (lines kept) when they hold non-ASCII bytes, and
    `#line` directives blanked, so that the driver's line numbers are the file's (less the header's).

    In GLSL ES, `mediump` and `lowp` become `highp`: the spec lets a driver compute in more precision
    than asked, desktop GPUs (where WebGL students test) do, and Mesa's half floats would otherwise
    grade the driver's rounding of a highlight instead of the student's lighting."""
    text = strip_comments(source.text) if not source.text.isascii() else source.text
    text = _without_line_directives(text) if "line" in text else text
    if _ES.search(strip_comments(source.header + source.text)):
        text = _LOW_PRECISION.sub(lambda m: "highp" if m.group(1) else m.group(0), text)
    return source.header + text


def driver_line_offset(source: ShaderSource) -> int:
    """What to add to a driver's line number to get the file's."""
    return leading_lines_stripped(driver_text(source)) - source.header.count("\n")


_PRECISION = re.compile(r"\bprecision\s+(?:lowp|mediump|highp)\s+\w+\s*;|\b(?:lowp|mediump|highp)\s+\w+\s+\w+")
ES100 = "#version 100\n"


def implied_es100(vertex: ShaderSource, fragment: ShaderSource) -> tuple[ShaderSource, ShaderSource, str | None]:
    """A WebGL 1 pair: no `#version` (GLSL ES 1.00 is implied there) and precision qualifiers, which a
    desktop driver rejects in the GLSL 1.10 it reads an unversioned shader as. Both stages get
    `#version 100` (the two must agree), with a note saying so. Any other pair comes back as it is."""
    if vertex.header or fragment.header or any(re.search(r"^\s*#\s*version\b", strip_comments(s.text), re.M)
                                               for s in (vertex, fragment)):
        return vertex, fragment, None
    if not any(_PRECISION.search(strip_comments(s.text)) for s in (vertex, fragment)):
        return vertex, fragment, None
    files = f"{vertex.file} and {fragment.file}" if vertex.file != fragment.file else f"the shaders in {vertex.file}"
    note = (f"{files} have no #version and use precision qualifiers: read as GLSL ES 1.00, as WebGL 1 reads them "
            "(`#version 100`)")
    return replace(vertex, header=ES100), replace(fragment, header=ES100), note


def leading_lines_stripped(text: str) -> int:
    """moderngl strips leading whitespace before compiling; the driver's line 1 is our line 1+k."""
    return text[: len(text) - len(text.lstrip())].count("\n")


_DECL = re.compile(
    r"\buniform\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+([^;]+);"
)


_STRUCT = re.compile(r"\bstruct\s+(\w+)\s*\{([^{}]*)\}")


def _struct_members(clean: str) -> dict[str, list[tuple[str, str]]]:
    """struct name -> its members as (type, name), for `uniform Material material;`."""
    out: dict[str, list[tuple[str, str]]] = {}
    for m in _STRUCT.finditer(clean):
        members = []
        for decl in m.group(2).split(";"):
            words = re.sub(r"\b(?:lowp|mediump|highp)\b", " ", decl).split(None, 1)
            if len(words) == 2:
                members += [(words[0], n.split("[")[0].strip()) for n in words[1].split(",")]
        out[m.group(1)] = [(t, n) for t, n in members if re.fullmatch(r"[A-Za-z_]\w*", n)]
    return out


def declared_uniforms(text: str) -> dict[str, tuple[str, int]]:
    """name -> (type, line) for every `uniform T a, b;` outside comments (blocks are not parsed); a
    uniform of a struct type also gives its members, as the driver names them (`material.diffuse`,
    and in an array of structs `lights[0].colour`, `lights[1].colour`, ...)."""
    clean = strip_comments(text)
    structs = _struct_members(clean)
    defined = dict(re.findall(r"^[ \t]*#[ \t]*define[ \t]+([A-Za-z_]\w*)[ \t]+(\d+)[ \t]*$", clean, re.M))
    out: dict[str, tuple[str, int]] = {}
    for m in _DECL.finditer(clean):
        line = clean.count("\n", 0, m.start()) + 1
        for part in m.group(2).split(","):
            name = part.split("=")[0].split("[")[0].strip()
            if re.fullmatch(r"[A-Za-z_]\w*", name):
                out[name] = (m.group(1), line)
                size = re.search(r"\[\s*(\w*)\s*\]", part.split("=")[0])
                given: str = size.group(1) if size else ""
                given = defined.get(given, given)  # [NR_POINT_LIGHTS], as LearnOpenGL sizes its arrays
                # an array sized by something else is left unnamed: no member to call unused by mistake
                count = min(int(given), 16) if given.isdigit() else 0
                for member_type, member in structs.get(m.group(1), ()):
                    if size is None:
                        out[f"{name}.{member}"] = (member_type, line)
                    for k in range(count if size else 0):
                        out[f"{name}[{k}].{member}"] = (member_type, line)
    return out


_STORAGE = re.compile(
    r"(?:^|[;}])\s*(?:layout\s*\([^)]*\)\s*)?(?:(?:flat|smooth|noperspective|centroid|invariant)\s+)*"
    r"\b(attribute|varying|in|out)\s+(?:(?:flat|smooth|noperspective|centroid|lowp|mediump|highp)\s+)*"
    r"(\w+)\s+([^;{}()]+);", re.M)


def declared_io(text: str) -> dict[str, tuple[str, str, int]]:
    """name -> (qualifier, type, line) for the global `attribute`/`varying`/`in`/`out` declarations."""
    return dict(_declared_io(text))  # a copy: the parse is shared


@lru_cache(maxsize=16)
def _declared_io(text: str) -> tuple[tuple[str, tuple[str, str, int]], ...]:
    # once a text: binding a program reads each of its texts more than once, and `init` binds its
    # solution's program once per candidate set-up it measures (authoring/fit.py)
    clean = strip_comments(text)
    out: dict[str, tuple[str, str, int]] = {}
    for m in _STORAGE.finditer(clean):
        line = clean.count("\n", 0, m.start(1)) + 1
        for part in m.group(3).split(","):
            name = part.split("[")[0].strip()
            if re.fullmatch(r"[A-Za-z_]\w*", name) and name not in out:
                out[name] = (m.group(1), m.group(2), line)
    return tuple(out.items())


_DESKTOP_VERSION = re.compile(r"^(\s*#\s*version\s+)(\d+)\b(?!\s+es\b)", re.M)


def lowered_version(source: ShaderSource, highest: int) -> tuple[ShaderSource, str | None]:
    """The source with a desktop `#version` above what the driver compiles (`highest`, e.g. 450)
    set to it, in its own line (no line moves), and a note saying so; as it is otherwise. A
    #version 460 shader that uses nothing 4.60 adds is then graded as the student wrote it."""
    code = strip_comments(source.text)
    m = _DESKTOP_VERSION.search(code)
    if not m or int(m.group(2)) <= highest:
        return source, None
    start, end = m.span(2)  # strip_comments keeps every offset: the same place in the text
    text = source.text[:start] + str(highest) + source.text[end:]
    note = (f"{source.file} asks for GLSL {_dotted(int(m.group(2)))} and was compiled as {_dotted(highest)}, "
            "the highest the grading machine's driver has")
    return replace(source, text=text), note


def _dotted(version: int) -> str:
    return f"{version // 100}.{version % 100:02d}"


# what a driver says of code that needs a newer GLSL than it compiles (Mesa: "... requires GLSL 4.60",
# "... not supported in GLSL 4.50", "extension ... unsupported"), and the built-ins GLSL 4.60 added
# (undeclared in 4.50): a shader's own mistakes say none of these
NEEDS_NEWER = re.compile(r"requires (?:GLSL|GL_|#?extension)|not supported in GLSL"
                         r"|\bextension\b.*\b(?:un|not )supported"
                         r"|\bgl_(?:BaseVertex|BaseInstance|DrawID)\b|\b(?:anyInvocation|allInvocations(?:Equal)?)\b",
                         re.I)


class Reads:
    """Whether the code reads a uniform, or a struct's member as GL names it (`light.position`,
    `lights[0].colour`): written outside its declaration, comments left out. A used struct keeps
    every member active in Mesa, so whether the code reads a member tells the name the student
    meant from one they declared and never used. Asked only of the names in question (two for
    one role), so a shader with a thousand members costs no more."""

    def __init__(self, texts: tuple[str, ...]) -> None:
        self._texts, self._code = texts, ""

    def __call__(self, name: str) -> bool:
        if not self._code:  # comments stripped on the first question only: most programs ask none
            self._code = "\n".join(strip_comments(t) for t in self._texts)
        code = self._code
        parts = [re.escape(p) for p in re.split(r"\[\d+\]|\.", name) if p]
        if not parts:
            return False
        # light.position, light . position, lights[i].position, lights[ 0 ].position
        uses = len(re.findall(r"\b" + r"\s*(?:\[[^\]]*\]\s*)?\.\s*".join(parts) + r"\b", code))
        if len(parts) > 1:  # the struct itself, handed on whole (`shade(light)`, `Light l = light;`): all of it
            whole = r"\b" + parts[0] + r"\b(?!\s*(?:\[[^\]]*\]\s*)?\.)"
            uses += max(0, len(re.findall(whole, code)) - len(re.findall(r"\buniform\b[^;]*" + whole, code)))
            return uses > 0
        return uses > len(re.findall(r"\buniform\b[^;]*\b" + parts[0] + r"\b", code))


def glsl_version(text: str, header: str = "") -> str:
    m = re.search(r"^\s*#\s*version\s+(\d+)(\s+es)?", strip_comments(header + text), re.M)
    if not m:
        return "110"
    return m.group(1) + (" es" if m.group(2) else "")


# Mesa: "0:12(5): error: ..."; other drivers: "ERROR: 0:12: ..." or "0(12) : error ..."
_LOG_LINE = [
    re.compile(r"^\s*\d+:(?P<line>\d+)\((?P<col>\d+)\):\s*(?P<msg>.*)$"),
    re.compile(r"^\s*(?:ERROR|WARNING):\s*\d+:(?P<line>\d+):\s*(?P<msg>.*)$"),
    re.compile(r"^\s*\d+\((?P<line>\d+)\)\s*:\s*(?P<msg>.*)$"),
]


def parse_compile_log(log: str, source: ShaderSource, *, kind: str = "compile") -> list[SourceProblem]:
    """Map a driver log back to the student's own file and line numbers."""
    offset = driver_line_offset(source)
    problems: list[SourceProblem] = []
    for raw in re.sub(r"(?<=\S)(?=error: )", "\n", log).splitlines():  # Mesa glues some messages together
        raw = raw.strip().lstrip(".").strip()  # Mesa ends link messages with "\n."
        if not raw or set(raw) <= {"="} or raw in {"vertex_shader", "fragment_shader", "Program"}:
            continue
        if raw.startswith(("GLSL Compiler failed", "GLSL Linker failed")):
            continue
        for pattern in _LOG_LINE:
            m = pattern.match(raw)
            if m:
                line = int(m.group("line")) + offset
                last = source.text.count("\n") + 1
                problems.append(SourceProblem(source.file, line if 1 <= line <= last else None,
                                              m.group("msg").strip(), kind))
                break
        else:
            problems.append(SourceProblem(source.file, None, raw, kind))
    problems = _candidates_folded(list(dict.fromkeys(problems)))  # the linker repeats itself
    return problems or [SourceProblem(source.file, None, "the driver rejected this shader without a message", kind)]


_NO_MATCH = re.compile(r"no matching function for call to `(\w+)\((.*?)\)'(?:; candidates are:)?")
_CANDIDATE = re.compile(r"^(?:error:)?\s+\w+\s+\w+\(.*\)$")


def _candidates_folded(problems: list[SourceProblem]) -> list[SourceProblem]:
    """Mesa's "no matching function for call to `max(float, vec2)'; candidates are:" and the
    overloads it lists (14 lines for max) as one error at the student's line, in plain words."""
    out: list[SourceProblem] = []
    for p in problems:
        m = _NO_MATCH.search(p.message)
        if m:
            args = m.group(2)
            out.append(replace(p, message=f"error: no version of `{m.group(1)}` takes ({args}): give every argument "
                                          f"a type it accepts (`{m.group(1)}(x, 0.0)` with a float 0.0, or the same "
                                          "vector types), and check the types of your variables"))
        elif out and _CANDIDATE.match(p.message) and out[-1].line == p.line and "no version of" in out[-1].message:
            continue  # one of the overloads listed
        else:
            out.append(p)
    return out


# -- varyings across the two stages ------------------------------------------------------------------

_LINK_NAME = re.compile(r"`(\w+)'|varying (\w+) not written")
_NOT_WRITTEN = re.compile(r"not written by vertex shader|has no matching output")
_TYPES = re.compile(r"declared as type `(\w+)', but fragment shader input declared as type `(\w+)'")


def _at(source: ShaderSource, line: int | None) -> str:
    return f"{source.file} line {line}" if line else source.file


def assigns(text: str, name: str) -> bool:
    """Whether `name` is assigned anywhere (`name = ...`, `name.xyz = ...`, `name[i] += ...`)."""
    clean = strip_comments(text)
    return re.search(rf"\b{re.escape(name)}\s*(?:\.\w+\s*|\[[^\]]*\]\s*)?[-+*/]?=(?!=)", clean) is not None


def reads(text: str, name: str) -> bool:
    """Whether `name` occurs in the code beyond its own declaration."""
    return len(re.findall(rf"\b{re.escape(name)}\b", strip_comments(text))) > 1


def varying_problem(name: str, vertex: ShaderSource, fragment: ShaderSource, *, kind: str,
                    driver: str = "") -> list[SourceProblem]:
    """One problem with a varying, told once, in the file to change: the vertex shader that does
    not declare or assign it (at its declaration where it has one), else the fragment shader."""
    v = declared_io(vertex.text).get(name)
    f = declared_io(fragment.text).get(name)
    v_line, f_line = (v[2] if v else None), (f[2] if f else None)
    types = _TYPES.search(driver)
    if types:
        message = (f"the varying `{name}` has different types in the two shaders: `{types.group(1)}` in "
                   f"{_at(vertex, v_line)}, `{types.group(2)}` in {_at(fragment, f_line)}; declare it the same in "
                   "both")
    elif _NOT_WRITTEN.search(driver) or not driver:
        if v is None:
            decl = f"{'varying' if f and f[0] == 'varying' else 'out'} {f[1] if f else 'vec3'} {name};"
            message = (f"{_at(fragment, f_line)} reads the varying `{name}`, but {vertex.file} does not declare "
                       f"it: add `{decl}` to {vertex.file} and assign it in main()")
        else:
            message = (f"{_at(fragment, f_line)} reads the varying `{name}`, but {vertex.file} never assigns it "
                       f"(declared at line {v_line}): assign it in main()")
    else:
        message = (f"{driver.rstrip('.')} (the varying `{name}`: {_at(vertex, v_line)}, {_at(fragment, f_line)})")
    fix_in_vertex = v is None or v_line is not None or f is None
    return [SourceProblem(vertex.file, v_line, message, kind) if fix_in_vertex else
            SourceProblem(fragment.file, f_line, message, kind)]


def link_problems(log: str, vertex: ShaderSource, fragment: ShaderSource) -> list[SourceProblem]:
    """A linker log, each varying it names located in both shaders."""
    declared = declared_io(vertex.text).keys() | declared_io(fragment.text).keys()
    problems: list[SourceProblem] = []
    for p in parse_compile_log(log, vertex, kind="link"):
        m = _LINK_NAME.search(p.message)
        name = (m.group(1) or m.group(2)) if m else None
        if name in declared:
            problems += varying_problem(name, vertex, fragment, kind="link", driver=p.message.removeprefix("error: "))
        elif _UNIFORM_LIMIT.search(p.message):
            if not any(q.message.startswith("the uniform array") for q in problems):  # the driver says it thrice
                problems.append(_uniform_limit(p.message, vertex, fragment))
        else:
            problems.append(p)
    return list(dict.fromkeys(problems))


_UNIFORM_LIMIT = re.compile(r"Too many (vertex|fragment) shader .*uniform|count of uniform locations")
_ARRAY = re.compile(r"\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)\s*\[\s*(\d+)\s*\]")


def _uniform_limit(message: str, vertex: ShaderSource, fragment: ShaderSource) -> SourceProblem:
    """Too many uniforms: at the largest uniform array of the stage the driver names (of both if none)."""
    stage = _UNIFORM_LIMIT.search(message)
    sources = {"vertex": [vertex], "fragment": [fragment]}.get(stage.group(1) if stage else "", [vertex, fragment])
    arrays = []
    for source in sources:
        clean = strip_comments(source.text)
        arrays += [(int(m.group(2)), source, m.group(1), clean.count("\n", 0, m.start()) + 1)
                   for m in _ARRAY.finditer(clean)]
    text = message.removeprefix("error: ")
    if not arrays:
        return SourceProblem(sources[0].file, None, text, "link")
    size, source, name, line = max(arrays, key=lambda a: a[0])
    return SourceProblem(source.file, line, f"the uniform array `{name}[{size}]` is larger than the GL driver allows "
                         f"({text}); a lighting shader needs a few uniforms, not thousands", "link")


def unwritten_varyings(vertex: ShaderSource, fragment: ShaderSource) -> list[SourceProblem]:
    """Varyings the fragment shader reads and the vertex shader never writes, where the linker let
    them through (GLSL 1.30 and later): they are undefined, in practice 0."""
    v_io = declared_io(vertex.text)
    out: list[SourceProblem] = []
    for name, (qualifier, _, _) in declared_io(fragment.text).items():
        if qualifier not in ("varying", "in") or not reads(fragment.text, name):
            continue
        v = v_io.get(name)
        if v is None or v[0] not in ("varying", "out") or not assigns(vertex.text, name):
            out += varying_problem(name, vertex, fragment, kind="link")
    return out
