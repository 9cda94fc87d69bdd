"""The README's rotlib example runs and prints what its comments promise."""

import re
import subprocess
import sys
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"


def test_readme_example_runs_and_rotates_x_to_z():
    text = README.read_text(encoding="utf-8")
    example = re.search(r"### Example\n\n```python\n(.*?)```", text, re.S).group(1)
    assert len(example.strip().splitlines()) <= 12, "the README promises a short example"
    out = subprocess.run([sys.executable, "-c", example], capture_output=True, text=True, check=True).stdout
    assert "120.0°" in out  # x -> y -> z is a 120° turn about (1, -1, 1)/√3
    assert re.search(r"\[22\.5 22\.5 22\.5 22\.5\]", out), out  # slerp: equal steps
