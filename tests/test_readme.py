"""The Python example of README.md runs as written."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_example_runs() -> None:
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)
    assert blocks, "README.md has no python example"
    namespace: dict[str, object] = {}
    for block in blocks:  # every example, in order, in one namespace
        exec(compile(block, str(README), "exec"), namespace)  # noqa: S102
    fit = namespace["fit"]
    assert 2.0 < fit.D < 3.0  # type: ignore[attr-defined]
