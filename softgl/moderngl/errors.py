"""moderngl's exception: ``moderngl.Error`` (an Exception), raised for GL and compile errors."""


class Error(Exception):
    """A GL error, a shader compile or link error, or a misuse of a moderngl object."""
