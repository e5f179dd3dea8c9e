"""GLSL tokens (GLSL 4.60 §3.6-§3.7): identifiers, keywords, literals, operators.

The preprocessor (preprocess.py) has already removed comments and directives, keeping
line numbers, so every token carries the line and column a GLSL programmer sees.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .errors import GLSLError


@dataclass(frozen=True)
class Token:
    kind: str          # "id", "int", "uint", "float", "op", "eof"
    text: str
    line: int
    col: int
    value: object = None


_OPERATORS = sorted("""<<= >>= ++ -- << >> <= >= == != && || ^^ += -= *= /= %= &= |= ^=
( ) [ ] { } . , ; : ? + - * / % < > ! ~ & | ^ = #""".split(), key=len, reverse=True)

_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r\f\v]+)
  | (?P<nl>\n)
  | (?P<float>(?:\d+\.\d*|\.\d+)(?:[eE][+-]?\d+)?(?:lf|LF|[fF])?|\d+[eE][+-]?\d+(?:lf|LF|[fF])?|\d+(?:lf|LF|[fF]))
  | (?P<int>0[xX][0-9a-fA-F]+[uU]?|\d+[uU]?)
  | (?P<id>[A-Za-z_][A-Za-z_0-9]*)
  | (?P<op>""" + "|".join(re.escape(o) for o in _OPERATORS) + r""")
""", re.VERBOSE)


def _int_value(text: str, line: int, col: int) -> tuple[str, int]:
    unsigned = text[-1] in "uU"
    digits = text[:-1] if unsigned else text
    if digits[:2] in ("0x", "0X"):
        value = int(digits, 16)
    elif len(digits) > 1 and digits[0] == "0":
        if any(c in "89" for c in digits):
            raise GLSLError(f"invalid octal constant '{text}'", line, col)
        value = int(digits, 8)
    else:
        value = int(digits)
    if value >= 1 << 32:
        raise GLSLError(f"integer constant '{text}' does not fit in 32 bits", line, col)
    if unsigned:
        return "uint", value
    return "int", value - (1 << 32) if value >= 1 << 31 else value   # GLSL: bit pattern kept


def tokenize(source: str, line: int = 1) -> list[Token]:
    """Split ``source`` (starting at ``line``) into tokens, ending with an "eof" token."""
    tokens, pos, line_start = [], 0, 0
    while pos < len(source):
        m = _TOKEN.match(source, pos)
        c = pos - line_start + 1
        if m is None:
            raise GLSLError(f"unexpected character {source[pos]!r}", line, c)
        kind, text = m.lastgroup, m.group()
        if kind == "nl":
            line, line_start = line + 1, m.end()
        elif kind == "float":
            tokens.append(Token("float", text, line, c, float(text.rstrip("fFlL"))))
        elif kind == "int":
            k, v = _int_value(text, line, c)
            tokens.append(Token(k, text, line, c, v))
        elif kind in ("id", "op"):
            tokens.append(Token(kind, text, line, c))
        pos = m.end()
    tokens.append(Token("eof", "", line, pos - line_start + 1))
    return tokens
