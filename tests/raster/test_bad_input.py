"""Bad input at the public boundary: clear errors naming the argument, or defined behaviour."""
import numpy as np
import pytest

import softgl as sg
from tests.helpers.raster import passthrough

TRI = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1]], np.float32)


def _draw(attrs=None, program=None, **kw):
    fb = sg.Framebuffer(8, 8)
    program = program or passthrough(fs=lambda f, u: np.ones((len(f.gl_FragCoord), 4), np.float32))
    sg.draw(fb, program, attrs or {"a_pos": TRI}, **kw)
    return fb


@pytest.mark.parametrize("w, h, exc, name", [(0, 4, ValueError, "width"), (4, 0, ValueError, "height"),
                                           (-1, 4, ValueError, "width"), (2.5, 4, TypeError, "width"),
                                           (4, 10**6, ValueError, "height")])
def test_framebuffer_size(w, h, exc, name):
    with pytest.raises(exc, match=name):
        sg.Framebuffer(w, h)


def test_attributes_of_different_lengths():
    with pytest.raises(ValueError, match="a_color"):
        _draw({"a_pos": TRI, "a_color": np.ones((2, 4), np.float32)})


@pytest.mark.parametrize("indices, exc", [([[0, 1, 3]], ValueError), ([[0, -1, 2]], ValueError),
                                          (np.array([[0.0, 1, 2]]), TypeError),
                                          ([[0, 1]], ValueError), ([[[0, 1, 2]]], ValueError)])
def test_bad_indices(indices, exc):
    with pytest.raises(exc, match="indices"):
        _draw(indices=indices)


@pytest.mark.parametrize("out", [{"v": TRI}, {"gl_Position": TRI[:, :3]}, {"gl_Position": TRI[:2]},
                                 {"gl_Position": TRI, "v_x": np.ones(2)}])
def test_bad_vertex_shader_output(out):
    with pytest.raises(ValueError, match="vertex shader"):
        _draw(program=sg.Program(lambda v, u: out, lambda f, u: None))


@pytest.mark.parametrize("fs, exc", [(lambda f, u: np.ones((len(f.gl_FragCoord), 3), np.float32), ValueError),
                                     (lambda f, u: np.ones(4, np.float32), ValueError),
                                     (lambda f, u: np.ones((len(f.gl_FragCoord), 4), int), TypeError)])
def test_bad_fragment_shader_output(fs, exc):
    with pytest.raises(exc, match="fragment shader"):
        _draw(program=passthrough(fs=fs))


def test_discard_needs_the_program_flag():
    def fs(f, u):
        f.discard(np.zeros(len(f.gl_FragCoord), bool))
        return np.ones((len(f.gl_FragCoord), 4), np.float32)
    with pytest.raises(ValueError, match="discard=True"):
        _draw(program=passthrough(fs=fs))


@pytest.mark.parametrize("kw, name", [({"cull_face": "sideways"}, "cull_face"),
                                      ({"depth_func": "lesser"}, "depth_func"),
                                      ({"blend": "multiply"}, "blend")])
def test_unknown_options(kw, name):
    with pytest.raises(ValueError, match=name):
        _draw(**kw)


def test_wrong_types():
    with pytest.raises(TypeError, match="fb"):
        sg.draw(None, passthrough(), {"a_pos": TRI})
    with pytest.raises(TypeError, match="program"):
        sg.draw(sg.Framebuffer(2, 2), lambda v, u: v, {"a_pos": TRI})
    with pytest.raises(TypeError, match="vertex"):
        sg.Program(vertex=None, fragment=lambda f, u: f)
    with pytest.raises(ValueError, match="attributes"):
        sg.draw(sg.Framebuffer(2, 2), passthrough(), {})


def test_empty_draw_and_incomplete_triple_are_defined():
    fb = _draw({"a_pos": np.concatenate([TRI, TRI[:2]])})    # trailing 2 vertices ignored
    assert (fb.color[..., 3] > 0).any()
    fb = _draw(indices=np.zeros((0, 3), int))
    assert (fb.color == 0).all()
