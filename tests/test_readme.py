"""The Python examples of README.md run as written and print what the README says they print.

Every ``print(...)  # → text`` line of the examples (or a ``print`` followed by a line
``# → text``) is compared with what the call printed, exactly as text; other comments are
prose.
"""

from __future__ import annotations

import io
import re
from pathlib import Path
from typing import Any

README = Path(__file__).resolve().parents[1] / "README.md"
EXPECTED = re.compile(r"^\s*print\(.*#\s*→\s*(?P<out>.+?)\s*$")
NEXT_LINE = re.compile(r"^\s*#\s*→\s*(?P<out>.+?)\s*$")  # or alone on the line below


def test_readme_examples_run_and_print_what_they_say() -> None:
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)
    assert blocks, "README.md has no python example"
    printed: list[str] = []

    def record(*args: Any, **kwargs: Any) -> None:  # the examples' print, one entry per call
        buf = io.StringIO()
        print(*args, **kwargs, file=buf)
        printed.append(buf.getvalue().rstrip("\n"))

    namespace: dict[str, object] = {"print": record}
    expected: list[str | None] = []
    for block in blocks:  # every example, in order, in one namespace
        lines = block.splitlines()
        for k, line in enumerate(lines):
            if re.match(r"^\s*print\(", line):
                m = EXPECTED.match(line)
                below = NEXT_LINE.match(lines[k + 1]) if k + 1 < len(lines) else None
                expected.append(m.group("out") if m else below.group("out") if below else None)
        exec(compile(block, str(README), "exec"), namespace)  # noqa: S102
    # one entry per print call of the examples (none prints in a loop)
    assert len(printed) == len(expected), (len(printed), len(expected))
    checked = 0
    for got, want in zip(printed, expected, strict=True):
        if want is not None:
            assert got == want, f"README says {want!r}, the example printed {got!r}"
            checked += 1
    assert checked >= 6
    fit = namespace["fit"]
    assert 2.0 < fit.D < 3.0  # type: ignore[attr-defined]
