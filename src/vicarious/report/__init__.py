"""Tables and figures from experiment results."""

from __future__ import annotations
