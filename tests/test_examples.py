"""Every documented example runs: the README's code blocks, examples/*.py and the docs skeleton."""

from __future__ import annotations

import re
import runpy
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"


def _python_blocks(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


@pytest.mark.parametrize("index", range(len(_python_blocks(README))))
def test_readme_python_blocks_run(index: int, capsys: pytest.CaptureFixture[str]) -> None:
    code = _python_blocks(README)[index]
    exec(compile(code, f"README.md block {index}", "exec"), {"__name__": "__readme__"})
    assert capsys.readouterr().out.strip()


def test_readme_first_block_prints_what_its_comments_say(
    capsys: pytest.CaptureFixture[str],
) -> None:
    exec(compile(_python_blocks(README)[0], "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "InstructionLogic"
    assert out[1] == "refuse_with_alternative"
    assert "power_strip.energized=true (iot:smart_plug/kitchen)" in out[2]


SCRIPTS = sorted([*ROOT.joinpath("examples").glob("*.py"), *ROOT.joinpath("docs").glob("*.py")])


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.name for p in SCRIPTS])
def test_example_scripts_run(script: Path, child_env: dict[str, str]) -> None:
    done = subprocess.run(
        [sys.executable, str(script)],
        capture_output=True,
        text=True,
        check=False,
        cwd=ROOT,
        env=child_env,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip()


def test_scripts_exist() -> None:
    names = {p.name for p in SCRIPTS}
    assert {"quickstart.py", "custom_provider.py", "skeleton_provider.py"} <= names


def test_runpy_does_not_leak_state() -> None:
    # examples are importable as modules too (no work at import time besides their demo guard)
    runpy.run_path(str(ROOT / "docs" / "skeleton_provider.py"), run_name="not_main")


DOC_BLOCKS = [
    (doc.name, i, code)
    for doc in sorted(ROOT.joinpath("docs").glob("*.md"))
    for i, code in enumerate(_python_blocks(doc))
]


def _trailing_comments(code: str) -> list[str]:
    lines = code.rstrip().splitlines()
    out: list[str] = []
    while lines and lines[-1].startswith("# "):
        out.insert(0, lines.pop()[2:])
    return out


@pytest.mark.parametrize(
    ("doc", "index", "code"), DOC_BLOCKS, ids=[f"{d}-{i}" for d, i, _ in DOC_BLOCKS]
)
def test_docs_python_blocks_print_what_they_claim(
    doc: str,
    index: int,
    code: str,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.chdir(ROOT)
    exec(compile(code, f"{doc} block {index}", "exec"), {"__name__": "__docs__"})
    printed = capsys.readouterr().out.strip().splitlines()
    claimed = _trailing_comments(code)
    if claimed:
        assert printed == claimed


def _console_runs(path: Path) -> list[tuple[str, list[str]]]:
    """``$ PYTHONPATH=. python …`` commands in console blocks, with the output shown under them."""
    runs = []
    for block in re.findall(r"```console\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S):
        lines = block.rstrip("\n").splitlines()
        if (
            len(lines) > 1
            and lines[0].startswith("$ PYTHONPATH=. python ")
            and all(not line.startswith("$") for line in lines[1:])
        ):
            runs.append((lines[0][len("$ PYTHONPATH=. python ") :], lines[1:]))
    return runs


CONSOLE = [
    (doc.name, cmd, out)
    for doc in sorted(ROOT.joinpath("docs").glob("*.md"))
    for cmd, out in _console_runs(doc)
]


@pytest.mark.parametrize(
    ("doc", "command", "shown"), CONSOLE, ids=[f"{d}:{c}" for d, c, _ in CONSOLE]
)
def test_docs_console_output_is_what_the_command_prints(
    doc: str, command: str, shown: list[str], child_env: dict[str, str]
) -> None:
    done = subprocess.run(
        [sys.executable, *command.split()],
        capture_output=True,
        text=True,
        check=False,
        cwd=ROOT,
        env=child_env,
    )
    printed = done.stdout.rstrip("\n").splitlines()
    if "..." in shown:  # an excerpt: each run of shown lines appears, in order, unchanged
        at = 0
        for run in "\n".join(shown).split("..."):
            part = run.strip("\n").splitlines()
            if not part:
                continue
            starts = [i for i in range(at, len(printed)) if printed[i : i + len(part)] == part]
            assert starts, f"not printed: {part}"
            at = starts[0] + len(part)
    else:
        assert printed == shown


def test_package_docstring_example() -> None:
    import doctest

    import wsm

    assert doctest.testmod(wsm).failed == 0
