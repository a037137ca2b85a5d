"""Pieces shared by the subcommands: exit codes and the argument parser class."""

from __future__ import annotations

import argparse

EXIT_PROCEED = 0
EXIT_INTERVENE = 1
EXIT_BAD_INPUT = 2


class Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors exit with the bad-input code."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, f"wsm: error: {message}\n")
