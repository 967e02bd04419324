"""examples/python/ex2.py runs, drawing with matplotlib where it is installed."""

import importlib.util
import subprocess
import sys

from command import SOURCE, python_environment


def test_the_example_runs(tmp_path):
    env = python_environment(MPLBACKEND="Agg")  # matplotlib, where installed, draws without a display
    completed = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "ex2.py")], cwd=tmp_path, env=env,
                               capture_output=True, text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr
    out = completed.stdout
    assert out.startswith("ex2: found, contacts [")
    assert "the two tests give the same grasp for every seed" in out
    for fc_test in ("qhull", "facet_enumeration"):
        assert f"{fc_test}: found " in out
    drawn = importlib.util.find_spec("matplotlib") is not None
    assert (tmp_path / "ex2.png").is_file() == drawn
    assert ("matplotlib is not installed: no figure" in out) != drawn
