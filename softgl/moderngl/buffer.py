"""moderngl's Buffer: a bytearray with write/read at byte offsets (GL 4.6 §6.2, §6.3)."""
from __future__ import annotations

import numpy as np

from .errors import Error


def as_bytes(name: str, data) -> bytes:
    """``data`` (bytes-like, a numpy array, anything with the buffer protocol) as bytes."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).tobytes()
    try:
        return bytes(memoryview(data))
    except TypeError:
        raise TypeError(f"{name}: expected bytes or an object with the buffer protocol, "
                        f"got {type(data).__name__}") from None


class Buffer:
    """ctx.buffer(data=None, reserve=0, dynamic=False)."""

    def __init__(self, ctx, data=None, reserve=0, dynamic=False):
        if data is not None and reserve:
            raise Error("data and reserve are mutually exclusive")
        self.ctx, self.dynamic, self.extra = ctx, bool(dynamic), None
        self._data = bytearray(as_bytes("data", data) if data is not None else bytes(int(reserve)))
        if not self._data:
            raise Error("the buffer cannot be empty")

    @property
    def size(self) -> int:
        return len(self._data)

    def write(self, data, offset: int = 0) -> None:
        """glBufferSubData: ``data`` at byte ``offset``."""
        b = as_bytes("data", data)
        if offset < 0 or offset + len(b) > len(self._data):
            raise Error(f"out of range: offset {offset} + {len(b)} bytes > buffer size {len(self._data)}")
        self._data[offset:offset + len(b)] = b

    def read(self, size: int = -1, offset: int = 0) -> bytes:
        """glGetBufferSubData: ``size`` bytes (-1: to the end) from byte ``offset``."""
        size = len(self._data) - offset if size < 0 else size
        if offset < 0 or offset + size > len(self._data):
            raise Error(f"out of range: offset {offset} + {size} bytes > buffer size {len(self._data)}")
        return bytes(self._data[offset:offset + size])

    def clear(self, size: int = -1, offset: int = 0, chunk=None) -> None:
        size = len(self._data) - offset if size < 0 else size
        fill = as_bytes("chunk", chunk) if chunk is not None else b"\0"
        if size % len(fill):
            raise Error("size must be a multiple of the chunk size")
        self.write(fill * (size // len(fill)), offset)

    def orphan(self, size: int = -1) -> None:
        self._data = bytearray(len(self._data) if size < 0 else size)

    def bytes(self) -> bytes:
        """The whole contents (softgl's own shorthand for read())."""
        return bytes(self._data)

    def release(self) -> None:
        self._data = bytearray()

    def bind_to_uniform_block(self, *args, **kwargs):
        raise NotImplementedError("softgl.moderngl: uniform blocks (Buffer.bind_to_uniform_block)")

    def bind_to_storage_buffer(self, *args, **kwargs):
        raise NotImplementedError("softgl.moderngl: storage buffers (Buffer.bind_to_storage_buffer)")
