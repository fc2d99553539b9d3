# The examples users start from still run, and write what they say.
import subprocess
import sys

from conftest import SOURCE


def test_the_python_tour_runs(tmp_path):
    done = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "tour.py"),
                           str(SOURCE / "scenes" / "dinner" / "dinner.step"), str(tmp_path)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    for name in ("tour-0.svg", "tour-1.svg", "tour-2.svg", "octahedron.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert "max |z|" in done.stdout
