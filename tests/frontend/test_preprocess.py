"""The preprocessor (GLSL 4.60 §3.3): macros, conditionals, version, line numbers kept."""
import pytest

from softgl.frontend.errors import GLSLError
from softgl.frontend.preprocess import preprocess


def texts(src):
    return [t.text for t in preprocess(src).tokens[:-1]]


def test_object_and_function_macros_expand():
    src = "#define N 4\n#define SQ(x) ((x) * (x))\nint a = SQ(N + 1);\n"
    assert texts(src) == "int a = ( ( 4 + 1 ) * ( 4 + 1 ) ) ;".split()


def test_if_elif_else_and_defined():
    src = "#define A 2\n#if A > 3\nx\n#elif defined(A) && A == 2\ny\n#else\nz\n#endif\n"
    assert texts(src) == ["y"]


def test_nested_conditionals_skip_inactive_directives():
    src = "#ifdef NOPE\n#if 1/0\n#error never\n#endif\n#else\nok\n#endif\n"
    assert texts(src) == ["ok"]


def test_tokens_keep_source_lines_across_comments_and_continuations():
    src = "/* one\n two */\n#define X \\\n  5\nint a = X; // c\n"
    toks = preprocess(src).tokens
    assert [(t.text, t.line) for t in toks[:3]] == [("int", 5), ("a", 5), ("=", 5)]
    assert toks[3].text == "5"


def test_version_and_profile():
    pre = preprocess("#version 330 core\nvoid main(){}\n")
    assert (pre.version, pre.profile) == (330, "core")
    assert texts("#version 130\nint v = __VERSION__;") == "int v = 130 ;".split()


def test_error_directive_and_unterminated_if_name_the_line():
    with pytest.raises(GLSLError, match=r"^2:1: #error stop here"):
        preprocess("\n#error stop here\n")
    with pytest.raises(GLSLError, match="#if without #endif"):
        preprocess("#if 1\nint a;\n")


def test_required_unknown_extension_is_an_error():
    with pytest.raises(GLSLError, match="GL_ARB_nothing"):
        preprocess("#extension GL_ARB_nothing : require\n")
    assert texts("#extension GL_ARB_nothing : enable\nx") == ["x"]
