"""softgl.compile tests: kernels are cached in $SOFTGL_CACHE/kernels (default ~/.cache/softgl/kernels),
so only a test run after a change to a shader, codegen or the texture kernels pays the numba compile."""
