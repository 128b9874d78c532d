"""The HTML report in a real browser: headless Chromium loads every embedded figure."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from vicarious.cli import main

#: Appended to a copy of the page: records, after load, whether each image decoded.
_PROBE = (
    "<script>window.addEventListener('load',function(){"
    "var r=[].map.call(document.images,function(i){return i.complete&&i.naturalWidth>0});"
    "var t=document.querySelector('table');var h=t?t.previousElementSibling:null;"
    "r={images:r,firstTable:h?h.textContent:null};"
    "var d=document.createElement('pre');d.id='imgcheck';d.textContent=JSON.stringify(r);"
    "document.body.appendChild(d);});</script>"
)


def _chromium() -> str:
    """The Chromium binary on PATH; without one the test is skipped (`.ci/run` sets the
    browser up as a step of its own, outside the tests)."""
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if not found:
        pytest.skip("no chromium on PATH: this test loads the report in a real browser")
    return found


def test_every_figure_loads_in_headless_chromium(tmp_path: Path) -> None:
    browser = _chromium()
    out = tmp_path / "run"
    names = ["forage-series1", "negative-signal", "vl-curves", "world-crossing"]
    assert main(["reproduce", "--quick", "--no-progress", "--out", str(out), "--only", *names]) == 0
    page = (out / "report" / "index.html").read_text()
    expected = page.count("<img ")
    assert expected >= 4
    probe = tmp_path / "probe.html"
    probe.write_text(page.replace("</body>", _PROBE + "</body>"))
    cmd = [
        browser,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        f"--user-data-dir={tmp_path / 'profile'}",
        "--virtual-time-budget=10000",
        "--dump-dom",
        probe.as_uri(),
    ]
    dom = subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False).stdout
    match = re.search(r'<pre id="imgcheck">([^<]*)</pre>', dom)
    assert match, f"the probe did not run; chromium printed: {dom[:300]}"
    found = json.loads(match.group(1))
    loaded = found["images"]
    assert len(loaded) == expected and all(loaded), loaded
    assert found["firstTable"] == "Overview"  # the verdict table is the first on the page
