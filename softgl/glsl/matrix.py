"""Matrix functions, GLSL 4.60 §8.6, and GLSL's matrix product ``*`` (§5.10).

A ``matCxR`` (C columns, R rows, C and R in 2..4) is a float32 array ``(..., C, R)``:
``m[..., i, :]`` is column i, as GLSL's ``m[i]``, and ``m[..., i, j]`` is GLSL's
``m[i][j]`` (column i, row j). That is the transpose of numpy's row-major reading, so
numpy's ``m @ v`` is not GLSL's ``m * v``; :func:`mul` is::

    GLSL            softgl
    m * v           mul(m, v)     # v (..., C) -> (..., R); sum over columns
    v * m           mul(v, m)     # v (..., R) -> (..., C); dot(v, column i)
    m * n           mul(m, n)     # (..., C, R) x (..., K, C) -> (..., K, R)

Sums run left to right in float32 (no BLAS), the order the compiled kernels use.
"""
from __future__ import annotations

import numpy as np

from ._args import as_float32, components, quiet
from .trace import Traced, traceable

_SIZES = (2, 3, 4)
_KINDS = ("mat*vec", "vec*mat", "mat*mat")


def _matrix(name: str, m, square: bool = False) -> np.ndarray:
    m = as_float32(name, m)
    if m.ndim < 2 or m.shape[-1] not in _SIZES or m.shape[-2] not in _SIZES:
        raise ValueError(f"{name}: expected a matrix of shape (..., C, R) with C, R in 2..4, got {m.shape}")
    if square and m.shape[-1] != m.shape[-2]:
        raise ValueError(f"{name}: expected a square matrix (..., N, N), got {m.shape}")
    return m


def _vector(name: str, v, n: int) -> np.ndarray:
    v = as_float32(name, v)
    if np.ndim(v) == 0 or components(name, v) != n:
        shape = f"last axis {components(name, v)}" if isinstance(v, Traced) else np.shape(v)
        raise ValueError(f"{name}: expected a vector of shape (..., {n}), got {shape}")
    return v


@traceable
def matrixCompMult(x, y):
    """Component-wise product ``x[i][j] * y[i][j]`` of two matCxR (§8.6)."""
    x, y = _matrix("x", x), _matrix("y", y)
    if x.shape[-2:] != y.shape[-2:]:
        raise ValueError(f"x is {x.shape[-2]}x{x.shape[-1]} but y is {y.shape[-2]}x{y.shape[-1]} (columns x rows)")
    with quiet():
        return x * y


@traceable
def outerProduct(c, r):
    """``c * r^T`` (§8.6): vecR ``c`` (..., R) and vecC ``r`` (..., C) -> matCxR (..., C, R).

    Column i is ``c * r[i]``: ``out[..., i, j] == c[..., j] * r[..., i]``.
    """
    c, r = as_float32("c", c), as_float32("r", r)
    for name, v in (("c", c), ("r", r)):
        if v.ndim == 0 or v.shape[-1] not in _SIZES:
            raise ValueError(f"{name}: expected a vector of shape (..., n) with n in 2..4, got {v.shape}")
    with quiet():
        return r[..., :, None] * c[..., None, :]


@traceable
def transpose(m):
    """matCxR (..., C, R) -> matRxC (..., R, C) (§8.6)."""
    return np.ascontiguousarray(np.swapaxes(_matrix("m", m), -1, -2))


def _minor(m: np.ndarray, col: int, row: int) -> np.ndarray:
    return np.delete(np.delete(m, col, axis=-2), row, axis=-1)


def _det(m: np.ndarray) -> np.ndarray:
    # Laplace expansion along row 0, columns left to right, in float32.
    n = m.shape[-1]
    if n == 1:
        return m[..., 0, 0]
    acc = m[..., 0, 0] * _det(_minor(m, 0, 0))
    for i in range(1, n):
        term = m[..., i, 0] * _det(_minor(m, i, 0))
        acc = acc - term if i % 2 else acc + term
    return acc


@traceable
def determinant(m):
    """Determinant of a mat2, mat3 or mat4 (..., N, N) (§8.6) -> ``(..., 1)`` float32."""
    m = _matrix("m", m, square=True)
    with quiet():
        return _det(m)[..., None]


@traceable
def inverse(m):
    """Inverse of a mat2, mat3 or mat4 (§8.6): the adjugate divided by the determinant.

    GLSL leaves a singular matrix undefined; softgl divides by its zero determinant, so
    the result holds inf or NaN.
    """
    m = _matrix("m", m, square=True)
    n = m.shape[-1]
    with quiet():
        det = _det(m)[..., None, None]
        # inverse[c][r] = (-1)^(r+c) * det(m without column r and row c) / det(m)
        adj = np.stack([np.stack([_det(_minor(m, r, c)) * np.float32((-1) ** (r + c)) for r in range(n)],
                                 axis=-1) for c in range(n)], axis=-2)
        return adj / det


def _mat_vec(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    acc = m[..., 0, :] * v[..., 0:1]
    for i in range(1, m.shape[-2]):
        acc = acc + m[..., i, :] * v[..., i:i + 1]
    return acc


def _vec_mat(v: np.ndarray, m: np.ndarray) -> np.ndarray:
    acc = v[..., None, 0] * m[..., :, 0]
    for j in range(1, m.shape[-1]):
        acc = acc + v[..., None, j] * m[..., :, j]
    return acc


@traceable
def mul(a, b, kind=None):
    """GLSL's ``a * b`` with a matrix operand (§5.10): ``kind`` is "mat*vec", "vec*mat" or "mat*mat".

    ``(n, 4)`` is both a batch of n vec4 and a matCxR, so the kind cannot always be read
    from the shapes: without ``kind``, an operand of one axis is a vector and the other a
    matrix (a uniform vector against a batch of matrices); any other call must name it.

    >>> m = np.float32([[1, 0], [0, 2], [3, 0]])     # mat3x2: columns (1,0), (0,2), (3,0)
    >>> mul(m, np.float32([1, 1, 1])).tolist(), mul(np.float32([1, 1]), m).tolist()
    ([4.0, 2.0], [1.0, 2.0, 3.0])
    """
    if kind is None:
        nd = (np.ndim(a), np.ndim(b))
        kind = "mat*vec" if nd[0] >= 2 and nd[1] == 1 else "vec*mat" if nd[0] == 1 and nd[1] >= 2 else None
        if kind is None:
            raise ValueError(f"kind: operands of shapes {np.shape(a)} and {np.shape(b)} need kind= "
                             f"one of {_KINDS}")
    if kind not in _KINDS:
        raise ValueError(f"kind: expected one of {_KINDS}, got {kind!r}")
    with quiet():
        if kind == "mat*vec":
            m = _matrix("a", a)
            return _mat_vec(m, _vector("b", b, m.shape[-2]))
        if kind == "vec*mat":
            m = _matrix("b", b)
            return _vec_mat(_vector("a", a, m.shape[-1]), m)
        m, n = _matrix("a", a), _matrix("b", b)
        if n.shape[-1] != m.shape[-2]:
            raise ValueError(f"a has {m.shape[-2]} columns but b has {n.shape[-1]} rows")
        return _mat_vec(m[..., None, :, :], n)
