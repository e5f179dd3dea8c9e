"""moderngl's buffer format strings ("3f 2f/i", "4f1", "2x4 i") read into numpy arrays.

A format is a sequence of tokens ``[count]type[size]`` and an optional divisor suffix
``/v`` (per vertex, the default), ``/i`` (per instance) or ``/r`` (one value per render).
Types: ``f`` float (size 1: unsigned byte, normalized to [0, 1]; 2: half; 4: float;
8: double), ``i`` signed and ``u`` unsigned integers (size 1, 2 or 4), ``x`` padding
bytes (``4x`` or ``x4`` skip four bytes). These are glVertexAttribPointer's types and
normalization (GL 4.6 §10.3.2, Table 10.3), laid out interleaved, as moderngl does.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

_TOKEN = re.compile(r"^(\d*)([fiux])(\d?)$")
_DTYPES = {("f", 1): np.uint8, ("f", 2): np.float16, ("f", 4): np.float32, ("f", 8): np.float64,
           ("i", 1): np.int8, ("i", 2): np.int16, ("i", 4): np.int32,
           ("u", 1): np.uint8, ("u", 2): np.uint16, ("u", 4): np.uint32}


@dataclass(frozen=True)
class Field:
    """One attribute's ``count`` values of numpy ``dtype`` at byte ``offset`` of each record."""
    offset: int
    count: int
    dtype: type
    normalized: bool


@dataclass(frozen=True)
class Layout:
    fields: tuple
    stride: int
    divisor: str          # "v", "i" or "r"

    def read(self, data: bytes, records: int | None = None) -> list[np.ndarray]:
        """The (records, count) arrays of every field from ``data`` (floats as float32/64)."""
        n = len(data) // self.stride if records is None else records
        if n * self.stride > len(data):
            raise ValueError(f"buffer: {len(data)} bytes hold fewer than {n} records of "
                             f"{self.stride} bytes")
        raw = np.frombuffer(data, np.uint8, n * self.stride).reshape(n, self.stride)
        out = []
        for f in self.fields:
            size = np.dtype(f.dtype).itemsize * f.count
            a = raw[:, f.offset:f.offset + size].copy().view(f.dtype).reshape(n, f.count)
            if f.normalized:
                a = a.astype(np.float32) / np.float32(255)
            elif a.dtype == np.float16:
                a = a.astype(np.float32)
            out.append(a)
        return out


def parse_format(fmt: str) -> Layout:
    """The Layout of a moderngl format string; ValueError naming the bad token otherwise."""
    if not isinstance(fmt, str):
        raise TypeError(f"format: expected a string such as '3f 2f', got {type(fmt).__name__}")
    body, divisor = fmt, "v"
    tokens = body.split()
    if tokens and "/" in tokens[-1]:
        tokens[-1], divisor = tokens[-1].split("/", 1)
        if divisor not in ("v", "i", "r"):
            raise ValueError(f"format {fmt!r}: unknown divisor '/{divisor}' (expected /v, /i or /r)")
        if not tokens[-1]:
            tokens.pop()
    fields, offset = [], 0
    for tok in tokens:
        m = _TOKEN.match(tok)
        if not m:
            raise ValueError(f"format {fmt!r}: cannot read token {tok!r}")
        count = int(m.group(1) or 1)
        kind, size = m.group(2), int(m.group(3) or (1 if m.group(2) == "x" else 4))
        if kind == "x":
            offset += count * size
            continue
        if (kind, size) not in _DTYPES:
            raise ValueError(f"format {fmt!r}: {kind}{size} is not a moderngl type")
        fields.append(Field(offset, count, _DTYPES[kind, size], kind == "f" and size == 1))
        offset += count * size
    if not fields and offset == 0:
        raise ValueError(f"format {fmt!r}: no attributes")
    return Layout(tuple(fields), offset, divisor)
