"""The report as Markdown (PNG figures beside it) and as one self-contained HTML page."""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path
from typing import Any

from vicarious import __version__
from vicarious.fileio import atomic_write_text
from vicarious.report.criteria import Row
from vicarious.report.model import Report, Section, difference
from vicarious.report.paper import deviations_of
from vicarious.runner.stats import BOOTSTRAP_RESAMPLES

__all__ = ["fmt", "render_html", "render_markdown"]

_TITLE = "Reproduction report: Crabbe & Hwa (CH) and Gatsoulis et al. (GMMH)"
_STATS = (
    "Statistics: mean ± standard deviation over the runs behind each number (n), and the "
    f"95 % percentile-bootstrap interval of the mean (scipy.stats.bootstrap, "
    f"{BOOTSTRAP_RESAMPLES} resamples). With several root seeds, each number is the mean over "
    "the root seeds and n counts them."
)
_HEAD = ("quantity", "paper", "ours", "sd", "95 % CI", "n", "ours − paper")


def fmt(value: Any) -> str:
    """A value for a table cell: numbers rounded for reading, None as a dash."""
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:.1f}" if abs(value) >= 10 else f"{value:.3g}"
    return str(value)


def _cells(row: Row) -> list[str]:
    ci = "—" if row.ci is None else f"[{fmt(row.ci[0])}, {fmt(row.ci[1])}]"
    paper = str(row.paper) if isinstance(row.paper, int | float) else fmt(row.paper)
    return [row.label, paper, fmt(row.ours), fmt(row.sd), ci, fmt(row.n), difference(row)]


def _config_text(section: Section) -> str:
    return json.dumps(section.config, sort_keys=True)


def _intro(report: Report) -> list[str]:
    lines = [f"Written by vicarious {__version__}. {_STATS}"]
    if report.quick:
        lines.insert(
            0, "QUICK RUN: every experiment at reduced size; the verdicts are indicative only."
        )
    return lines


#: The overview's columns: one line per experiment, its headline beside the paper's.
_OVERVIEW = ("experiment", "reproduces", "headline", "paper", "ours", "verdict", "root seeds")


def _headlines(section: Section) -> list[Row]:
    """The rows of ``section`` that state the paper's main claim (``Row.headline``: one
    per imitator), else its first row with both the paper's value and ours."""
    marked = [r for r in section.rows if r.headline]
    if marked:
        return marked
    first = next((r for r in section.rows if r.paper is not None and r.ours is not None), None)
    return [] if first is None else [first]


def _overview(report: Report) -> list[list[str]]:
    rows = []
    for s in report.sections:
        seeds = ", ".join(map(str, s.seeds))
        heads = _headlines(s)
        if not heads:
            rows.append([s.name, s.paper or "—", "—", "—", "—", s.verdict.level, seeds])
        # The verdict stands on the first row, the judged imitator's; the others show
        # the imitators beside it.
        for i, head in enumerate(heads):
            label, paper, ours = _cells(head)[:3]
            verdict = s.verdict.level if i == 0 else "(beside)"
            rows.append([s.name, s.paper or "—", label, paper, ours, verdict, seeds])
    return rows


def render_markdown(report: Report, path: Path) -> Path:
    """Write ``REPORT.md``; the figures are the PNG files beside it."""
    out: list[str] = [f"# {_TITLE}", ""]
    out += [f"{line}\n" for line in _intro(report)]
    # The verdicts first: a reader sees in one screen what holds; the general deviations
    # from the papers come after the experiments.
    out += ["## Overview", "", "| " + " | ".join(_OVERVIEW) + " |", "|" + "---|" * len(_OVERVIEW)]
    out += ["| " + " | ".join(c.replace("|", "/") for c in r) + " |" for r in _overview(report)]
    out += ["", "## Paper numbers no experiment here reproduces", ""]
    out += ["| result | quantity | paper | ours |", "|---|---|---|---|"]
    out += [f"| {g} | {q} | {p} | {w} |" for g, q, p, w in report.not_run]
    for s in report.sections:
        out += ["", f"## {s.name}", "", f"*{s.paper}*" if s.paper else "", ""]
        out += [f"**What the paper did.** {s.did}", "", f"**What it found.** {s.found}", ""]
        if s.status != "done":
            out += [f"**Not run.** {s.status}"]
            continue
        out += [f"**Our configuration.** `{_config_text(s)}`", ""]
        out += [f"**Seeds.** root seed(s) {', '.join(map(str, s.seeds))}", ""]
        out += ["| " + " | ".join(_HEAD) + " |", "|" + "---|" * len(_HEAD)]
        out += ["| " + " | ".join(c.replace("|", "/") for c in _cells(r)) + " |" for r in s.rows]
        out += ["", f"**Verdict: {s.verdict.level}** — {s.verdict.reason}.", ""]
        out += [f"![{f.name}]({f.name})" for f in s.figures]
        own = deviations_of(s.name)
        if own:
            out += ["", "**Where this reproduction departs from the paper.**", ""]
            out += [f"- **{title}.** {text}" for title, text in own]
    out += ["", "## Deviations from the papers", ""]
    out += [f"- **{title}.** {text}" for title, text in deviations_of(None)]
    atomic_write_text(path, "\n".join(out) + "\n")
    return path


def _table(
    head: tuple[str, ...] | list[str], rows: list[list[str]], verdict_column: int | None = None
) -> str:
    """An HTML table; the cells of ``verdict_column`` are coloured by their level."""

    def cell(k: int, text: str) -> str:
        if k == verdict_column:
            level = html.escape(text.split(maxsplit=1)[0] if text else "")
            return f"<td class='{level}'><b>{html.escape(text)}</b></td>"
        return f"<td>{html.escape(text)}</td>"

    th = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    body = "".join("<tr>" + "".join(cell(k, c) for k, c in enumerate(r)) + "</tr>" for r in rows)
    return f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def _image(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    alt = html.escape(path.name)
    return (
        f'<figure><img alt="{alt}" src="data:image/png;base64,{data}">'
        f"<figcaption>{alt}</figcaption></figure>"
    )


_CSS = (
    "body{font-family:sans-serif;max-width:62em;margin:2em auto;padding:0 1em;line-height:1.4}"
    "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:.2em .5em;"
    "font-size:.9em;text-align:left}th{background:#eee}img{max-width:100%}"
    ".reproduced{color:#060}.partly{color:#a60}.not{color:#a00}code{font-size:.85em}"
    ".banner{background:#fe9;padding:.5em}"
)


def render_html(report: Report, path: Path) -> Path:
    """Write ``index.html`` with every figure embedded as a data: URI."""
    e = html.escape
    parts = [
        f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>{e(_TITLE)}</title>"
    ]
    parts.append(f"<style>{_CSS}</style></head><body><h1>{e(_TITLE)}</h1>")
    for i, line in enumerate(_intro(report)):
        cls = " class='banner'" if report.quick and i == 0 else ""
        parts.append(f"<p{cls}>{e(line)}</p>")
    parts.append("<h2>Overview</h2>")
    parts.append(_table(_OVERVIEW, _overview(report), verdict_column=_OVERVIEW.index("verdict")))
    parts.append("<h2>Paper numbers no experiment here reproduces</h2>")
    parts.append(_table(("result", "quantity", "paper", "ours"), [list(r) for r in report.not_run]))
    for s in report.sections:
        parts.append(f"<h2 id='{e(s.name)}'>{e(s.name)}</h2><p><i>{e(s.paper)}</i></p>")
        parts.append(
            f"<p><b>What the paper did.</b> {e(s.did)}</p><p><b>What it found.</b> {e(s.found)}</p>"
        )
        if s.status != "done":
            parts.append(f"<p><b>Not run.</b> {e(s.status)}</p>")
            continue
        parts.append(f"<p><b>Our configuration.</b> <code>{e(_config_text(s))}</code></p>")
        parts.append(f"<p><b>Seeds.</b> root seed(s) {e(', '.join(map(str, s.seeds)))}</p>")
        parts.append(_table(_HEAD, [_cells(r) for r in s.rows]))
        level = s.verdict.level.split()[0]
        parts.append(
            f"<p><b>Verdict: <span class='{e(level)}'>{e(s.verdict.level)}</span></b> — "
            f"{e(s.verdict.reason)}.</p>"
        )
        parts += [_image(f) for f in s.figures]
        own = deviations_of(s.name)
        if own:
            parts.append("<p><b>Where this reproduction departs from the paper.</b></p><ul>")
            parts += [f"<li><b>{e(t)}.</b> {e(x)}</li>" for t, x in own]
            parts.append("</ul>")
    parts.append("<h2>Deviations from the papers</h2><ul>")
    parts += [f"<li><b>{e(t)}.</b> {e(x)}</li>" for t, x in deviations_of(None)]
    parts.append("</ul></body></html>")
    atomic_write_text(path, "\n".join(parts) + "\n")
    return path
