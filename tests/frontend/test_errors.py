"""Compile errors a GLSL programmer understands: the line, the column, what is wrong."""
import pytest

import softgl as sg
from tests.frontend.frontend_helpers import VERTEX, fragment


def compile_fs(src):
    return sg.Program.from_glsl(VERTEX, src)


def test_the_lecture_vec4_direction_names_line_and_vec3():
    src = ("#version 130\nuniform samplerCube uCubeTex;\nin vec2 uv;\nout vec4 color;\n"
           "void main() {\n  vec4 dir = vec4(uv, 1.0, 0.0);\n  color = texture(uCubeTex, dir);\n}\n")
    with pytest.raises(sg.GLSLError, match=r"fragment 7:29: texture\(samplerCube, \.\.\.\) takes a vec3 coordinate, got 'vec4'"):
        compile_fs(src)


def test_undeclared_identifier_suggests_a_name():
    with pytest.raises(sg.GLSLError, match=r"fragment 7:16: undeclared identifier 'colr' \(did you mean 'color'\?\)"):
        compile_fs(fragment("  float x = 1.0;\n  color = vec4(colr);"))


def test_no_matching_overload_lists_candidates():
    with pytest.raises(sg.GLSLError, match=r"no matching overload for dot\(vec3, vec2\); candidates are:\n  float dot\(float, float\)"):
        compile_fs(fragment("  color = vec4(dot(vec3(1.0), vec2(1.0)));"))


def test_constructor_component_counts():
    with pytest.raises(sg.GLSLError, match=r"not enough components for constructor 'vec4': 4 needed, 3 given"):
        compile_fs(fragment("  color = vec4(uv, 1.0);"))
    with pytest.raises(sg.GLSLError, match=r"too many arguments to constructor 'vec2'"):
        compile_fs(fragment("  color = vec4(vec2(uv, 1.0), 0.0, 1.0);"))


def test_type_errors():
    with pytest.raises(sg.GLSLError, match=r"cannot convert initializer from 'float' to 'int'"):
        compile_fs(fragment("  int i = 1.5;\n  color = vec4(0.0);"))
    with pytest.raises(sg.GLSLError, match=r"cannot assign to 'k' \(a uniform\)"):
        compile_fs(fragment("  k = 1.0;\n  color = vec4(k);", "uniform float k;"))
    with pytest.raises(sg.GLSLError, match=r"a condition must be a scalar bool, got 'float'"):
        compile_fs(fragment("  if (uv.x) color = vec4(1.0);"))


def test_link_error_for_an_unwritten_input():
    fs = "#version 130\nin vec3 normal;\nout vec4 c;\nvoid main() { c = vec4(normal, 1.0); }\n"
    with pytest.raises(sg.GLSLError, match=r"link fragment shader input 'normal' is not written"):
        compile_fs(fs)


def test_unsupported_features_are_named():
    from softgl.frontend import Unsupported
    with pytest.raises(Unsupported, match=r"unsupported: texture lookups on sampler1DArray"):
        compile_fs(fragment("  color = texture(t, vec2(uv.x, 0.0));", "uniform sampler1DArray t;"))
