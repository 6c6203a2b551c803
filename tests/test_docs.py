"""The tutorial's Python examples run as written (README.md's and docs/api.md's, with
what they print: tests/test_docs_code.py)."""

import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


@pytest.mark.parametrize("document", ["docs/tutorial.md"])  # README.md: test_docs_code.py
def test_python_blocks_run(document, monkeypatch):
    monkeypatch.chdir(ROOT)  # the examples use paths relative to a clone
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / document).read_text(), flags=re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, document, "exec"), {"__name__": "docs"})


def test_readme_names_the_set_up_commands_ci_runs():
    text = README.read_text()
    setup = text.split("<!-- setup -->")[1].split("<!-- /setup -->")[0]
    commands = [line for line in setup.splitlines() if line.startswith("python")]
    assert len(commands) == 2 and "pytest" in commands[1]
