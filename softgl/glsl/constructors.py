"""Vector constructors, GLSL 4.60 §5.4.2.

``vec4(v.xyz, 1.0)``: arguments are vectors ``(..., k)``, per-element floats ``(..., 1)``
or Python floats; they are broadcast over the leading axes and concatenated along the
last one. A single scalar argument fills every component, as ``vec3(0.5)`` does.
"""
from __future__ import annotations

import numpy as np

from ._args import as_float32, broadcast_leading, components
from .trace import traceable


def _construct(n: int, args) -> np.ndarray:
    if not args:
        raise ValueError(f"vec{n}: expected at least one argument")
    names = [f"vec{n} argument {i}" for i in range(len(args))]
    parts = [as_float32(name, a) for name, a in zip(names, args)]
    parts = [p[..., None] if np.ndim(p) == 0 and not isinstance(p, float) else p for p in parts]
    sizes = [components(name, p) for name, p in zip(names, parts)]
    if len(parts) == 1 and sizes[0] == 1:
        parts, sizes = parts * n, sizes * n
    total = sum(sizes)
    if total < n:
        raise ValueError(f"vec{n}: arguments give {total} components, expected {n}")
    # GLSL drops extra components of the last argument only (vec3(v4) takes xyz).
    if total - sizes[-1] >= n:
        raise ValueError(f"vec{n}: too many arguments ({total} components)")
    parts = broadcast_leading(*parts)
    out = np.concatenate(parts, axis=-1)
    return out if total == n else out[..., :n].copy()


@traceable
def vec2(*args) -> np.ndarray:
    """Build ``(..., 2)`` float32 vectors (§5.4.2)."""
    return _construct(2, args)


@traceable
def vec3(*args) -> np.ndarray:
    """Build ``(..., 3)`` float32 vectors (§5.4.2).

    >>> vec3(np.zeros((2, 2)), 1.0).tolist()
    [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
    """
    return _construct(3, args)


@traceable
def vec4(*args) -> np.ndarray:
    """Build ``(..., 4)`` float32 vectors (§5.4.2), e.g. ``vec4(rgb, 1.0)``."""
    return _construct(4, args)
