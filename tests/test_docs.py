"""The README's Python examples run as written."""

import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_blocks_run():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {"__name__": "readme"})


def test_readme_names_the_set_up_commands_ci_runs():
    text = README.read_text()
    setup = text.split("<!-- setup -->")[1].split("<!-- /setup -->")[0]
    commands = [line for line in setup.splitlines() if line.startswith("python")]
    assert len(commands) == 2 and "pytest" in commands[1]
