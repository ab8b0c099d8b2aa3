"""The Python of README.md and docs/*.md runs, so the documentation cannot drift from the package.

Every block fenced ```python in a file is run, in order, in one namespace per file (a later block
may use what an earlier one defined), in a temporary working folder. A block whose output the
document shows is followed by a ```text block starting with the comment line "# output"; the
block's printed output must equal it. Blocks fenced otherwise are not run: ```py marks Python that
needs what the tests do not have (a camera's SDK, a detector), ```sh shell lines.
"""

import contextlib
import io
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCUMENTS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
BLOCK = re.compile(r"^```(python|text)\n(.*?)^```$", re.MULTILINE | re.DOTALL)


def python_blocks(text):
    """(code, expected output or None) for each ```python block of `text`."""
    blocks = []
    for match in BLOCK.finditer(text):
        tag, body = match.group(1), match.group(2)
        if tag == "python":
            blocks.append([body, None])
        elif blocks and blocks[-1][1] is None and body.startswith("# output\n"):
            blocks[-1][1] = body[len("# output\n"):]
    return blocks


DOCUMENTED = [(d, python_blocks(d.read_text(encoding="utf-8"))) for d in DOCUMENTS]
DOCUMENTED = [(d, blocks) for d, blocks in DOCUMENTED if blocks]


def test_the_python_guide_has_runnable_blocks():
    assert any(d.name == "python.md" for d, _ in DOCUMENTED)


@pytest.mark.parametrize("document,blocks", DOCUMENTED, ids=[d.name for d, _ in DOCUMENTED])
def test_every_python_block_runs(document, blocks, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__main__"}
    for number, (code, expected) in enumerate(blocks, start=1):
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            exec(compile(code, f"{document.name}, python block {number}", "exec"), namespace)
        if expected is not None:
            assert printed.getvalue() == expected, f"{document.name}, python block {number}"
