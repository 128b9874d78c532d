"""The reactive package's own exception (it imports nothing else from the project)."""

from __future__ import annotations

__all__ = ["ReactiveError"]


class ReactiveError(ValueError):
    """A bad setting or a bad input to a reactive module; the message says which and why."""
