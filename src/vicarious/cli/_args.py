"""Argument types shared by the commands."""

from __future__ import annotations

import argparse

__all__ = ["seed"]


def seed(text: str) -> int:
    """A seed: a whole number ≥ 0 (numpy's SeedSequence takes no other)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"a seed must be a whole number ≥ 0, got {text!r}"
        ) from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"a seed must be a whole number ≥ 0, got {value}")
    return value
