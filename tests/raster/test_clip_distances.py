"""User clip distances (GL 4.6 §13.7.1): points where an enabled gl_ClipDistance[i] < 0 are
clipped away, the distance interpolated linearly along each edge."""
import numpy as np
import pytest

import softgl as sg

TRI = np.float32([[-1, -1], [3, -1], [-1, 3]])


def vs(v, u):
    x = v.a_pos[:, :1]
    return {"gl_Position": sg.vec4(v.a_pos, 0.0, 1.0), "gl_ClipDistance": np.concatenate([x - 0.5, -x], axis=1)}


def fs(f, u):
    return np.ones((len(f.gl_FragCoord), 4), np.float32)


@pytest.mark.parametrize("backend", ["numba", "numpy"])
@pytest.mark.parametrize("enabled, lit_columns", [((), range(8)), ((0,), range(6, 8)), ((1,), range(0, 4)),
                                                   ((0, 1), [])])
def test_enabled_planes_clip(backend, enabled, lit_columns):
    fb = sg.Framebuffer(8, 8)
    with sg.use_backend(backend):
        sg.draw(fb, sg.Program(vs, fs, compile=False), {"a_pos": TRI}, clip_distances=enabled)
    lit = np.flatnonzero(fb.color[4, :, 0] == 1).tolist()
    assert lit == list(lit_columns)        # x - 0.5 >= 0 keeps pixel centres x > 0.5 (cols 6, 7)


def test_bad_plane_index_is_named():
    with pytest.raises(ValueError, match="clip_distances"):
        sg.draw(sg.Framebuffer(4, 4), sg.Program(vs, fs, compile=False), {"a_pos": TRI}, clip_distances=(9,))
