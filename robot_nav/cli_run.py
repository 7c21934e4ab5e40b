"""The ``robot-nav run`` subcommand (simulated runs)."""

from __future__ import annotations

import argparse


def add_run_command(subparsers: argparse._SubParsersAction) -> None:
    """Register ``run``; filled in with the simulator."""
