"""The README's Python example runs and converges to its target."""

import contextlib
import io
import pathlib
import re

README = pathlib.Path(__file__).parents[3] / "README.md"


def test_readme_example_runs_and_reaches_the_target():
    text = README.read_text()
    block = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    assert len(block.strip().splitlines()) <= 12
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, str(README), "exec"), {})
    mode, *q = out.getvalue().replace("[", " ").replace("]", " ").split()
    assert mode == "rate_damping"
    # 0.2 rad about Z: q = (0, 0, sin 0.1, cos 0.1) = (0, 0, 0.0998, 0.9950).
    assert [float(x) for x in q] == [0.0, 0.0, 0.0998, 0.995]
