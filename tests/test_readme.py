"""The README's Python examples run as written and print what the README says they print."""

from __future__ import annotations

import contextlib
import io
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
#: Each Python block, with the ``text`` block that follows it after "It prints:", if any.
BLOCKS = re.findall(
    r"```python\n(.*?)```\n(?:\nIt prints:\n\n```text\n(.*?)```\n)?",
    README.read_text(),
    flags=re.S,
)


def test_the_readme_has_examples_with_their_output() -> None:
    assert len(BLOCKS) >= 3
    assert sum(bool(printed) for _, printed in BLOCKS) >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_block_prints_what_the_readme_says(index: int) -> None:
    code, printed = BLOCKS[index]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, f"README.md block {index}", "exec"), {})
    assert out.getvalue() == printed
