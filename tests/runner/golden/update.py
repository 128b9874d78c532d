"""Write ``quick.json`` from a quick reproduction: ``python update.py RUN_DIR``.

RUN_DIR is the output of ``vicarious reproduce --quick --out RUN_DIR``. Run it only when a
change is meant to move the quick results, and say in the commit which fields moved.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def golden(run_dir: Path) -> dict[str, object]:
    """Every experiment's metrics and paper values, by name, from RUN_DIR's seed-0 results."""
    out: dict[str, object] = {}
    for folder in sorted((run_dir / "results").iterdir()):
        doc = json.loads((folder / "seed-0" / "results.json").read_text())
        out[folder.name] = {"metrics": doc["metrics"], "paper_values": doc["paper_values"]}
    return out


if __name__ == "__main__":
    target = Path(__file__).with_name("quick.json")
    target.write_text(json.dumps(golden(Path(sys.argv[1])), indent=1, sort_keys=True) + "\n")
    print(f"wrote {target}")
