"""The example script runs as written (coarse grids)."""

import os
import subprocess
import sys

import xarray as xr


def test_example_script_runs(hulls, tmp_path):
    script = hulls.parent / "examples" / "barge_sweep.py"
    env = dict(os.environ, SEASTRIP_EXAMPLE_QUICK="1")
    result = subprocess.run([sys.executable, str(script), str(tmp_path)], env=env, capture_output=True, text=True,
                            timeout=600)
    assert result.returncode == 0, result.stderr
    with xr.open_dataset(tmp_path / "barge_sweep.nc") as sweep:
        assert sweep.sizes["loading.draft"] == 3 and sweep.sizes["loading.kg"] == 4
    assert (tmp_path / "barge.nc").exists()
