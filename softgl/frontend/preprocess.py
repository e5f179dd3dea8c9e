"""The GLSL preprocessor (GLSL 4.60 §3.3): directives, macros, conditional compilation.

Comments and line continuations are removed first, keeping every line's number, so the
tokens that come out carry the positions of the source a programmer wrote. Supported:
``#version`` (and its profile), ``#extension``, ``#define`` (object- and function-like),
``#undef``, ``#if/#ifdef/#ifndef/#elif/#else/#endif`` with ``defined``, ``#error``,
``#line`` (renumbering the lines after it), ``#pragma`` (ignored), and the predefined ``__LINE__``,
``__FILE__``, ``__VERSION__``, ``GL_core_profile`` / ``GL_compatibility_profile``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from .errors import GLSLError
from .lexer import Token, tokenize

#: Extensions softgl implements (the preprocessor defines their names, §3.3).
SUPPORTED_EXTENSIONS: frozenset = frozenset()


@dataclass
class Macro:
    params: tuple | None        # None: object-like
    body: list


@dataclass
class Preprocessed:
    tokens: list
    version: int = 110
    profile: str = "compatibility"          # "core", "compatibility" or "es"
    extensions: dict = field(default_factory=dict)


def _strip_comments(source: str) -> list[str]:
    """Comments become spaces (newlines kept); a backslash-newline joins lines (§3.2)."""
    def blank(m):
        return re.sub(r"[^\n]", " ", m.group())
    source = re.sub(r"/\*.*?(\*/|\Z)", blank, source, flags=re.S)
    source = re.sub(r"//[^\n]*", "", source)
    lines, out, carry = source.split("\n"), [], 0
    for i, text in enumerate(lines):
        if out and out[-1].endswith("\\"):
            out[-1] = out[-1][:-1] + text
            carry += 1
            continue
        out.extend([""] * carry)
        carry = 0
        out.append(text)
    out.extend([""] * carry)
    return out


class _Preprocessor:
    def __init__(self, source: str, defines: dict | None):
        self.lines = _strip_comments(source)
        self.macros: dict[str, Macro] = {}
        self.result = Preprocessed([])
        for name, value in (defines or {}).items():
            self.macros[name] = Macro(None, tokenize(str(value))[:-1])

    def error(self, msg, line, col=1):
        raise GLSLError(msg, line, col)

    # ----- macro expansion -----
    def expand(self, tokens: list, hide: frozenset = frozenset()) -> list:
        out, i = [], 0
        while i < len(tokens):
            t = tokens[i]
            m = self.macros.get(t.text) if t.kind == "id" and t.text not in hide else None
            if t.kind == "id" and t.text == "__LINE__":
                out.append(Token("int", str(t.line), t.line, t.col, t.line))
            elif t.kind == "id" and t.text == "__FILE__":
                out.append(Token("int", "0", t.line, t.col, 0))
            elif t.kind == "id" and t.text == "__VERSION__":
                v = self.result.version
                out.append(Token("int", str(v), t.line, t.col, v))
            elif m is None:
                out.append(t)
            elif m.params is None:
                body = [Token(b.kind, b.text, t.line, t.col, b.value) for b in m.body]
                out.extend(self.expand(body, hide | {t.text}))
            elif i + 1 < len(tokens) and tokens[i + 1].text == "(":
                args, i = self.arguments(tokens, i + 2, t)
                if len(args) != len(m.params) and not (len(m.params) == 0 and args == [[]]):
                    self.error(f"macro '{t.text}' takes {len(m.params)} arguments, "
                               f"got {len(args)}", t.line, t.col)
                actual = {p: self.expand(a, hide) for p, a in zip(m.params, args)}
                body = []
                for b in m.body:
                    if b.kind == "id" and b.text in actual:
                        body.extend(actual[b.text])
                    else:
                        body.append(Token(b.kind, b.text, t.line, t.col, b.value))
                out.extend(self.expand(body, hide | {t.text}))
                continue
            else:
                out.append(t)        # a function-like macro's name without '(' is plain
            i += 1
        return out

    def arguments(self, tokens, i, at):
        args, cur, depth = [], [], 0
        while i < len(tokens):
            t = tokens[i]
            if t.text == "(":
                depth += 1
            elif t.text == ")":
                if depth == 0:
                    args.append(cur)
                    return args, i + 1
                depth -= 1
            elif t.text == "," and depth == 0:
                args.append(cur)
                cur = []
                i += 1
                continue
            cur.append(t)
            i += 1
        self.error(f"unterminated call of macro '{at.text}'", at.line, at.col)

    # ----- #if expressions -----
    def condition(self, tokens, line) -> bool:
        resolved, i = [], 0
        while i < len(tokens):
            t = tokens[i]
            if t.text == "defined":
                j = i + 1
                paren = j < len(tokens) and tokens[j].text == "("
                j += paren
                if j >= len(tokens) or tokens[j].kind != "id":
                    self.error("'defined' needs a macro name", line, t.col)
                v = int(tokens[j].text in self.macros)
                resolved.append(Token("int", str(v), t.line, t.col, v))
                i = j + 1 + paren
                continue
            resolved.append(t)
            i += 1
        expanded = [Token("int", "0", t.line, t.col, 0) if t.kind == "id" else t
                    for t in self.expand(resolved)]
        if not expanded:
            self.error("#if with no expression", line)
        from .parser import parse_constant_int
        return parse_constant_int(expanded + [Token("eof", "", line, 0)]) != 0

    # ----- directives -----
    def run(self) -> Preprocessed:
        # stack entries: (this branch active, some branch taken, parent active)
        stack, seen_code, offset = [], False, 0
        for physical, text in enumerate(self.lines, 1):
            number = physical + offset
            active = all(s[0] for s in stack)
            stripped = text.lstrip()
            if not stripped.startswith("#"):
                if active and stripped:
                    toks = tokenize(text, number)[:-1]
                    seen_code = seen_code or bool(toks)
                    self.result.tokens.extend(self.expand(toks))
                continue
            col = len(text) - len(stripped) + 1
            toks = tokenize(" " * (col) + stripped[1:], number)[:-1]
            if not toks:
                continue                                     # the null directive
            name, rest = toks[0].text, toks[1:]
            if name in ("if", "ifdef", "ifndef"):
                if not active:
                    stack.append((False, True, False))
                    continue
                if name == "if":
                    v = self.condition(rest, number)
                else:
                    if not rest or rest[0].kind != "id":
                        self.error(f"#{name} needs a macro name", number, col)
                    v = (rest[0].text in self.macros) == (name == "ifdef")
                stack.append((v, v, True))
            elif name in ("elif", "else"):
                if not stack:
                    self.error(f"#{name} without #if", number, col)
                _, taken, parent = stack[-1]
                if parent and not taken:
                    v = True if name == "else" else self.condition(rest, number)
                    stack[-1] = (v, v, parent)
                else:
                    stack[-1] = (False, True, parent)
            elif name == "endif":
                if not stack:
                    self.error("#endif without #if", number, col)
                stack.pop()
            elif not active:
                continue
            elif name == "define":
                self.define(rest, number, col)
            elif name == "undef":
                if rest:
                    self.macros.pop(rest[0].text, None)
            elif name == "version":
                if seen_code or self.result.tokens:
                    self.error("#version must come before anything else", number, col)
                if not rest or rest[0].kind != "int":
                    self.error("#version needs a number", number, col)
                self.result.version = rest[0].value
                prof = rest[1].text if len(rest) > 1 else ("core" if rest[0].value >= 150 else
                                                          "compatibility")
                self.result.profile = prof
                self.macros["GL_core_profile"] = Macro(None, tokenize("1")[:-1])
                if prof == "compatibility":
                    self.macros["GL_compatibility_profile"] = Macro(None, tokenize("1")[:-1])
                if prof == "es":
                    self.macros["GL_ES"] = Macro(None, tokenize("1")[:-1])
            elif name == "extension":
                ext = rest[0].text if rest else ""
                behaviour = rest[2].text if len(rest) > 2 else ""
                if behaviour == "require" and ext not in SUPPORTED_EXTENSIONS and ext != "all":
                    self.error(f"extension '{ext}' is not supported", number, col)
                self.result.extensions[ext] = behaviour
            elif name == "error":
                self.error("#error " + " ".join(t.text for t in rest), number, col)
            elif name == "line":                 # the next line is line N (§3.4)
                if not rest or rest[0].kind != "int":
                    self.error("#line needs a line number", number, col)
                offset = rest[0].value - physical - 1
            elif name == "pragma":
                pass
            else:
                self.error(f"unknown directive '#{name}'", number, col)
        if stack:
            self.error("#if without #endif", len(self.lines))
        self.result.tokens.append(Token("eof", "", len(self.lines), 1))
        return self.result

    def define(self, rest, line, col):
        if not rest or rest[0].kind != "id":
            self.error("#define needs a macro name", line, col)
        name = rest[0].text
        if name.startswith("GL_"):
            self.error(f"macro name '{name}' is reserved", line, col)
        params = None
        body = rest[1:]
        # a function-like macro: '(' right after the name, no space (§3.3)
        if body and body[0].text == "(" and body[0].col == rest[0].col + len(name):
            close = next((k for k, t in enumerate(body) if t.text == ")"), None)
            if close is None:
                self.error(f"#define {name}: missing ')'", line, col)
            params = tuple(t.text for t in body[1:close] if t.text != ",")
            body = body[close + 1:]
        old = self.macros.get(name)
        new = Macro(params, body)
        if old is not None and (old.params, [t.text for t in old.body]) != (params, [t.text for t in body]):
            self.error(f"macro '{name}' redefined differently", line, col)
        self.macros[name] = new


def preprocess(source: str, defines: dict | None = None) -> Preprocessed:
    """Preprocess GLSL ``source`` into tokens; ``defines`` are extra object-like macros."""
    if not isinstance(source, str):
        raise TypeError(f"source: expected GLSL source as a str, got {type(source).__name__}")
    return _Preprocessor(source, defines).run()
