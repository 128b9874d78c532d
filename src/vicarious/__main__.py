"""``python -m vicarious``: the command line."""

from __future__ import annotations

import sys

from vicarious.cli import main

sys.exit(main())
