"""Helpers shared by the CLI tests."""

from __future__ import annotations

from irb140_env.cli import main


def run_cli(argv, capsys) -> str:
    """`irb140 ARGV` in this process: asserts exit code 2 and one line; returns it."""
    try:
        code = main(argv)
    except SystemExit as exit_:  # argparse's errors
        code = exit_.code
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]
