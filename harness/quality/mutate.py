"""Mutants of the reference shaders: wrong shaders made automatically, to measure what scenes catch.

Pure text work, no GL. The reference (one variant, its MISTAKE_* switches off) is flattened:
conditionals resolved, comments dropped. Each expression in a function body is parsed, and each
mutation operator rewrites one spot of it, or every use of one input:

  input     a uniform, attribute or varying replaced by a plausible constant, or by another
            input of the same type (every use in a stage: the shader ignores that input)
  operator  + - * / swapped
  operand   one side of a + - * dropped (a term or a factor left out)
  call      normalize, max, min, clamp, pow removed (the argument kept); reflect's arguments
            swapped
  sign      a unary minus dropped, a - b turned into b - a, an argument of reflect or dot negated
  w1        a direction built with w = 1: vec4(x, 0.0) -> vec4(x, 1.0), normalize(x) ->
            normalize(vec4(x, 1.0)).xyz
  swizzle   a swizzle reversed (.xyz -> .zyx)
  literal   0.0 <-> 1.0
  stage     the lighting computed in the other stage (the other reference model)

A mutant that does not compile is stillborn; quality/validate.py renders the rest.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass

from ..glsl import DIRECTIVE, ShaderSource, declared_io, declared_uniforms, resolve_conditionals, strip_comments

KINDS = ("input", "operator", "operand", "call", "sign", "w1", "swizzle", "literal", "stage")


@dataclass(frozen=True)
class Mutant:
    id: str  # stable within one reference: "<kind>:<stage>:<line>:<n>"
    kind: str  # one of KINDS
    stage: str  # "vertex" | "fragment" | "both"
    line: int  # in the flattened source (0 for a whole-stage change)
    before: str  # the code it changes
    after: str  # what it becomes
    vertex: ShaderSource
    fragment: ShaderSource

    @property
    def description(self) -> str:
        if self.kind == "stage":
            return self.after
        return f"{self.stage} line {self.line}: `{self.before}` -> `{self.after}`"


# -- flattening ----------------------------------------------------------------------------------



def flatten(text: str) -> str:
    """The code a reference source compiles to: conditionals resolved with its own `#define`s,
    directives other than #version and comments dropped, blank lines squeezed."""
    out: list[str] = []
    numbers: dict[str, str] = {}  # a #define'd number the code itself uses (an array's size, LIGHTS)
    for line in resolve_conditionals(strip_comments(text), strict=True).split("\n"):
        m = DIRECTIVE.match(line)
        if not m:
            if numbers:
                line = re.sub(r"\b[A-Z_][A-Z0-9_]*\b", lambda w: numbers.get(w.group(0), w.group(0)), line)
            if line.strip() or (out and out[-1].strip()):
                out.append(line.rstrip())
        elif m.group(1) == "version":
            out.append(line.strip())
        elif m.group(1) == "define":
            name, _, value = m.group(2).partition(" ")
            if value.strip().isdigit():
                numbers[name] = value.strip()
        else:
            raise ValueError(f"unexpected `#{m.group(1)}` in a reference shader")
    return "\n".join(out).strip() + "\n"


# -- parsing -------------------------------------------------------------------------------------

_TOKEN = re.compile(r"\s*(?:(\d+\.\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|\d+(?:[eE][-+]?\d+)?)"
                    r"|([A-Za-z_]\w*)|(<=|>=|==|!=|&&|\|\||\+=|-=|\*=|/=|\+\+|--|[-+*/=<>!(){}\[\];,.?:]))")


@dataclass(frozen=True)
class Tok:
    text: str
    kind: str  # "num" | "id" | "op"
    start: int  # character offsets in the source
    end: int


def tokenize(text: str) -> list[Tok]:
    toks, pos = [], 0
    while pos < len(text):
        if text[pos].isspace():
            pos += 1
            continue
        if text[pos] == "#":  # #version: not code
            end = text.find("\n", pos)
            pos = len(text) if end < 0 else end
            continue
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read the reference shader at {text[pos:pos + 20]!r}")
        kind = "num" if m.group(1) else "id" if m.group(2) else "op"
        s = m.start(m.lastindex or 0)
        toks.append(Tok(m.group(m.lastindex or 0), kind, s, m.end()))
        pos = m.end()
    return toks


@dataclass(frozen=True)
class Node:
    kind: str  # "num" | "id" | "bin" | "unary" | "call" | "member" | "index" | "paren"
    start: int  # character span in the source
    end: int
    value: str = ""  # the operator, the name, the number or the swizzle
    kids: tuple[Node, ...] = ()


_PREC = {"||": 1, "&&": 2, "==": 3, "!=": 3, "<": 4, ">": 4, "<=": 4, ">=": 4, "+": 5, "-": 5, "*": 6, "/": 6}


class _Parser:
    def __init__(self, toks: list[Tok], i: int) -> None:
        self.toks, self.i = toks, i

    def peek(self) -> Tok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self, text: str | None = None) -> Tok:
        t = self.peek()
        if t is None or (text is not None and t.text != text):
            raise ValueError(f"expected {text!r}")
        self.i += 1
        return t

    def expr(self, min_prec: int = 1) -> Node:
        left = self.unary()
        while True:
            t = self.peek()
            if t is None or t.kind != "op" or _PREC.get(t.text, 0) < min_prec:
                return left
            self.i += 1
            right = self.expr(_PREC[t.text] + 1)
            left = Node("bin", left.start, right.end, t.text, (left, right))

    def unary(self) -> Node:
        t = self.peek()
        if t is not None and t.text in ("-", "!", "+"):
            self.i += 1
            operand = self.unary()
            return Node("unary", t.start, operand.end, t.text, (operand,))
        return self.postfix(self.primary())

    def primary(self) -> Node:
        t = self.take()
        if t.kind == "num":
            return Node("num", t.start, t.end, t.text)
        if t.text == "(":
            inner = self.expr()
            close = self.take(")")
            return Node("paren", t.start, close.end, "", (inner,))
        if t.kind == "id":
            if self.peek() is not None and self.peek().text == "(":  # type: ignore[union-attr]
                self.take("(")
                args: list[Node] = []
                if self.peek() is not None and self.peek().text != ")":  # type: ignore[union-attr]
                    args.append(self.expr())
                    while self.peek() is not None and self.peek().text == ",":  # type: ignore[union-attr]
                        self.take(",")
                        args.append(self.expr())
                close = self.take(")")
                return Node("call", t.start, close.end, t.text, tuple(args))
            return Node("id", t.start, t.end, t.text)
        raise ValueError(f"unexpected {t.text!r}")

    def postfix(self, node: Node) -> Node:
        while (t := self.peek()) is not None and t.text in (".", "["):
            self.i += 1
            if t.text == ".":
                name = self.take()
                node = Node("member", node.start, name.end, name.text, (node,))
            else:
                index = self.expr()
                close = self.take("]")
                node = Node("index", node.start, close.end, "", (node, index))
        return node


def expressions(text: str) -> list[Node]:
    """The expressions of the function bodies: right of `=` (and `+=` ...), after `return`, in
    `if (...)`. What it cannot parse it leaves alone."""
    toks = tokenize(text)
    out, depth, i = [], 0, 0
    while i < len(toks):
        t = toks[i]
        if t.text == "{":
            depth += 1
        elif t.text == "}":
            depth -= 1
        elif depth > 0 and (t.text in ("=", "+=", "-=", "*=", "/=", "return")
                            or (t.text == "(" and i > 0 and toks[i - 1].text == "if")):
            try:
                p = _Parser(toks, i + 1)
                out.append(p.expr())
                i = p.i - 1
            except ValueError:
                pass
        i += 1
    return out


def _walk(node: Node) -> Iterator[Node]:
    yield node
    for kid in node.kids:
        yield from _walk(kid)


# -- the operators ------------------------------------------------------------------------------

_SWAPS = {"+": ("-", "*"), "-": ("+",), "*": ("+", "/"), "/": ("*",)}
_REMOVABLE = ("normalize", "max", "min", "clamp", "pow")


def _spots(text: str) -> Iterator[tuple[str, int, int, str]]:
    """(kind, start, end, replacement) for every one-spot mutation of a flattened source."""
    src = text.__getitem__
    for root in expressions(text):
        for n in _walk(root):
            if n.kind == "bin" and n.value in _SWAPS:
                left, right = n.kids
                for op in _SWAPS[n.value]:
                    yield "operator", n.start, n.end, f"{src(slice(left.start, left.end))} {op} " \
                                                      f"{src(slice(right.start, right.end))}"
                yield "operand", n.start, n.end, src(slice(left.start, left.end))
                yield "operand", n.start, n.end, src(slice(right.start, right.end))
                if n.value == "-":
                    yield "sign", n.start, n.end, f"({src(slice(right.start, right.end))} - " \
                                                  f"{src(slice(left.start, left.end))})"
            elif n.kind == "unary" and n.value == "-":
                yield "sign", n.start, n.end, src(slice(n.kids[0].start, n.kids[0].end))
            elif n.kind == "call":
                args = [src(slice(a.start, a.end)) for a in n.kids]
                if n.value in _REMOVABLE and args:
                    yield "call", n.start, n.end, f"({args[0]})"
                if n.value == "reflect" and len(args) == 2:
                    yield "call", n.start, n.end, f"reflect({args[1]}, {args[0]})"
                if n.value in ("reflect", "dot") and len(args) == 2:
                    for k, a in enumerate(n.kids):
                        if not (a.kind == "unary" and a.value == "-"):
                            flipped = [*args]
                            flipped[k] = f"-{args[k]}" if a.kind in ("id", "member", "call", "paren") \
                                else f"-({args[k]})"
                            yield "sign", n.start, n.end, f"{n.value}({', '.join(flipped)})"
                if n.value == "normalize" and len(args) == 1:
                    yield "w1", n.start, n.end, f"normalize(vec4({args[0]}, 1.0)).xyz"
                if n.value == "vec4" and len(args) == 2 and n.kids[1].kind == "num" \
                        and float(n.kids[1].value) == 0.0:
                    yield "w1", n.kids[1].start, n.kids[1].end, "1.0"
            elif n.kind == "member" and len(n.value) > 1 and n.value[::-1] != n.value:
                yield "swizzle", n.start, n.end, f"{src(slice(n.kids[0].start, n.kids[0].end))}.{n.value[::-1]}"
            elif n.kind == "num" and "." in n.value and float(n.value) in (0.0, 1.0):
                yield "literal", n.start, n.end, "1.0" if float(n.value) == 0.0 else "0.0"


# plausible constants a student writes instead of an input: the framework's usual values, by role
# first and by type otherwise
_CONSTANT_BY_NAME = {
    "shininess": "32.0", "lightPosition": "vec4(0.0, 0.0, 1.0, 0.0)", "attenuation": "vec3(1.0, 0.0, 0.0)",
    "vNormal": "vec3(0.0, 0.0, 1.0)", "lPos": "vec3(0.0, 0.0, 1.0)", "vNorm": "vec3(0.0, 0.0, 1.0)",
}
_CONSTANT_BY_TYPE = {"float": "1.0", "vec2": "vec2(1.0)", "vec3": "vec3(1.0)", "vec4": "vec4(1.0)",
                     "mat3": "mat3(1.0)", "mat4": "mat4(1.0)"}


def _body_uses(text: str) -> dict[str, list[tuple[int, int]]]:
    """name -> spans of its uses inside function bodies (not its declaration, not a member .name)."""
    spans: dict[str, list[tuple[int, int]]] = {}
    depth = 0
    toks = tokenize(text)
    for k, t in enumerate(toks):
        depth += t.text == "{"
        depth -= t.text == "}"
        if depth > 0 and t.kind == "id" and not (k and toks[k - 1].text == "."):
            spans.setdefault(t.text, []).append((t.start, t.end))
    return spans


def _inputs(text: str, stage: str) -> dict[str, tuple[str, str]]:
    """name -> (type, "uniform" | "stream") of what a stage reads from outside: uniforms, and
    attributes (vertex) or varyings (fragment)."""
    out = {n: (t, "uniform") for n, (t, _) in declared_uniforms(text).items()}
    for n, (q, t, _) in declared_io(text).items():
        if (stage == "vertex" and q in ("attribute", "in")) or (stage == "fragment" and q in ("varying", "in")):
            out[n] = (t, "stream")
    return out


def _line_of(text: str, at: int) -> tuple[int, str]:
    start = text.rfind("\n", 0, at) + 1
    end = text.find("\n", at)
    return text.count("\n", 0, at) + 1, text[start:end if end >= 0 else None].strip()


def mutants(vertex: ShaderSource, fragment: ShaderSource,
            other_model: tuple[ShaderSource, ShaderSource] | None = None) -> tuple[Mutant, ...]:
    """Every distinct mutant of a reference program (flattened first); `other_model` is the other
    reference model's program, for the stage mutant."""
    flat = {"vertex": flatten(vertex.text), "fragment": flatten(fragment.text)}
    files = {"vertex": vertex.file, "fragment": fragment.file}
    seen = {(flat["vertex"], flat["fragment"])}
    out: list[Mutant] = []

    def add(kind: str, stage: str, at: int, before: str, after: str, texts: dict[str, str]) -> None:
        key = (texts["vertex"], texts["fragment"])
        if key in seen:
            return
        seen.add(key)
        line = _line_of(flat[stage], at)[0] if stage in flat else 0
        out.append(Mutant(f"{kind}:{stage}:{line}:{sum(m.kind == kind for m in out)}", kind, stage, line, before,
                          after, ShaderSource("vertex", files["vertex"], texts["vertex"]),
                          ShaderSource("fragment", files["fragment"], texts["fragment"])))

    for stage, text in flat.items():
        inputs = _inputs(text, stage)
        used = _body_uses(text)
        for name, (typ, where) in inputs.items():
            uses = used.get(name)
            if not uses:
                continue
            replacements = [_CONSTANT_BY_NAME.get(name, _CONSTANT_BY_TYPE.get(typ, ""))]
            replacements += [other for other, same in inputs.items() if same == (typ, where) and other != name
                             and other in used]  # another uniform or another varying
            for rep in filter(None, replacements):
                new = text
                for s, e in reversed(uses):
                    new = new[:s] + rep + new[e:]
                add("input", stage, uses[0][0], name, rep, {**flat, stage: new})
        for kind, s, e, rep in _spots(text):
            add(kind, stage, s, text[s:e], rep, {**flat, stage: text[:s] + rep + text[e:]})
    if other_model is not None:
        ov, of = other_model
        add("stage", "both", 0, "", "the lighting computed in the other stage",
            {"vertex": flatten(ov.text), "fragment": flatten(of.text)})
    return tuple(out)
