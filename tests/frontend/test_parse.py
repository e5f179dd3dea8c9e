"""The parser (GLSL 4.60 §9) on the constructs a tree-sitter grammar misses, and errors."""
import pytest

from softgl.frontend import ast as A
from softgl.frontend.errors import GLSLError
from softgl.frontend.parser import parse
from softgl.frontend.preprocess import preprocess


def unit(src):
    pre = preprocess(src)
    return parse(pre.tokens, pre.version)


def test_array_constructors_and_array_types():
    decls = unit("#version 430\nvoid main() { float a[] = float[](1.0, 2.0); vec2[2] b; }")
    body = decls[0].body.body
    assert isinstance(body[0].declarators[0].init, A.Call)
    assert body[0].declarators[0].init.callee.dims == [None]
    assert body[1].type.dims and body[1].declarators[0].name == "b"


def test_logical_xor_const_in_parameters_and_precedence():
    decls = unit("bool f(const in float x) { return x > 1.0 ^^ x < 0.0 || true; }")
    p = decls[0].params[0]
    assert (p.qualifier, p.type.qualifiers) == ("in", ("const",))
    ret = decls[0].body.body[0].value
    assert ret.op == "||" and ret.left.op == "^^"          # ^^ binds tighter than ||


def test_version_dependent_keywords():
    decls = unit("#version 110\nvoid main() { float mat2x3 = 1.0; }")   # not a type in 1.10
    assert decls[0].body.body[0].declarators[0].name == "mat2x3"


def test_syntax_error_names_line_and_column():
    with pytest.raises(GLSLError, match=r"^3:9: syntax error: expected ';'"):
        unit("void main()\n{\n  int a b;\n}")
