"""softgl.numba_config: every kernel stays valid plain Python under NUMBA_DISABLE_JIT=1.

A representative subset of the suite (the rasterizer's setup and clip kernels against
their references, the envmap footprint kernel, the texture kernels on NaN and inf) reruns
in a subprocess with the JIT off, as numba_config's docstring promises.
"""
import os
import subprocess
import sys
from pathlib import Path

import softgl

TESTS = Path(__file__).parent
SUBSET = ["raster/test_setup_paths.py", "envmap/test_footprint.py",
          "texture/test_paths_agree.py::test_nan_and_inf_inputs_are_defined_on_both_paths"]


def test_the_subset_passes_with_the_jit_disabled(tmp_path):
    env = dict(os.environ, NUMBA_DISABLE_JIT="1", SOFTGL_CACHE=str(tmp_path / "cache"))
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                           *(str(TESTS / t) for t in SUBSET)],
                          cwd=Path(softgl.__file__).parents[1], env=env, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert " passed" in proc.stdout and "skipped" not in proc.stdout.splitlines()[-1]

