"""The report of a reproduction: one section per experiment, built from ``results/``."""

from __future__ import annotations

import json
import shutil
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from vicarious.experiments import EXPERIMENTS
from vicarious.report.criteria import Row, Verdict, compare, verdict, verdict_over_seeds
from vicarious.report.figures import plot_comparison
from vicarious.report.model import Report, Section, number
from vicarious.report.paper import NOT_RUN, PAPER_SUMMARIES
from vicarious.report.render import render_html, render_markdown
from vicarious.runner.reproduce import Finalized
from vicarious.runner.stats import summarise

__all__ = ["build_report", "write_report"]


def _combine(label: str, rows: list[Row], rng: np.random.Generator) -> Row:
    """One row from the same row of several root seeds: statistics over the seeds."""
    values = [number(r.ours) for r in rows]
    if all(v is not None for v in values):
        s = summarise([v for v in values if v is not None], rng)
        return Row(
            label,
            rows[0].paper,
            s["mean"],
            s["std"],
            (s["ci_low"], s["ci_high"]),
            len(rows),
            headline=rows[0].headline,
        )
    texts = list(dict.fromkeys(str(r.ours) for r in rows))
    return Row(label, rows[0].paper, " / ".join(texts), headline=rows[0].headline)


def _section(name: str, docs: list[dict[str, Any]], out: Path, figdir: Path) -> Section:
    first = docs[0]
    did, found = PAPER_SUMMARIES.get(name, (first.get("summary", ""), "see the paper values"))
    per_seed = [compare(d) for d in docs]
    rng = np.random.default_rng([len(docs), 2**21])
    rows = (
        per_seed[0]
        if len(docs) == 1
        else [_combine(r.label, [rs[i] for rs in per_seed], rng) for i, r in enumerate(per_seed[0])]
    )
    verdicts = [verdict(d) for d in docs]
    pooled = verdict_over_seeds(docs) if len(docs) > 1 else None
    if pooled is not None:
        good = sum(v.level == "reproduced" for v in verdicts)
        final = Verdict(
            pooled.level, f"{pooled.reason} (each seed alone: reproduced in {good} of {len(docs)})"
        )
    elif len({v.level for v in verdicts}) == 1:
        suffix = f" (same in all {len(docs)} root seeds)" if len(docs) > 1 else ""
        final = Verdict(verdicts[0].level, verdicts[0].reason + suffix)
    else:
        good = sum(v.level == "reproduced" for v in verdicts)
        final = Verdict(
            "partly",
            f"reproduced in {good} of {len(docs)} root seeds; seed 0: {verdicts[0].reason}",
        )
    section = Section(
        name=name,
        paper=first["paper"],
        did=did,
        found=found,
        config=first["config"],
        seeds=[int(d["root_seed"]) for d in docs],
        rows=rows,
        verdict=final,
        runtime_s=sum(float(d.get("runtime_s", 0.0)) for d in docs),
    )
    source = out / "results" / name / f"seed-{first['root_seed']}"
    for fig in first.get("figures", []):
        target = figdir / f"{name}-{fig}"
        shutil.copyfile(source / fig, target)
        section.figures.append(target)
    both = [(r.label, number(r.paper), number(r.ours)) for r in rows]
    pairs = [(label, p, o) for label, p, o in both if p is not None and o is not None and p != 0]
    if pairs:
        target = figdir / f"{name}-vs-paper.png"
        plot_comparison(str(target), f"{name}: ours beside the paper's", pairs)
        section.figures.append(target)
    return section


def build_report(out: Path, entries: Sequence[Finalized]) -> Report:
    """Assemble the report of the run in ``out`` from its finalized experiments."""
    figdir = out / "report"
    figdir.mkdir(parents=True, exist_ok=True)
    names = list(dict.fromkeys(e.experiment for e in entries))
    sections: list[Section] = []
    quick = False
    for name in names:
        mine = [e for e in entries if e.experiment == name]
        docs = [json.loads(e.path.read_text(encoding="utf-8")) for e in mine if e.path is not None]
        if docs:
            quick = quick or any(bool(d["config"].get("quick")) for d in docs)
            sections.append(_section(name, docs, out, figdir))
        missing = [e for e in mine if e.path is None]
        if missing:
            done = sum(e.done for e in missing)
            total = sum(e.total for e in missing)
            note = "; ".join(n for e in missing for n in e.notes) or (
                f"incomplete: {done} of {total} tasks done — rerun `vicarious reproduce` "
                "with the same flags to finish"
            )
            did, found = PAPER_SUMMARIES.get(name, ("", ""))
            sections.append(
                Section(
                    name,
                    "",
                    did,
                    found,
                    {},
                    [e.root_seed for e in missing],
                    [],
                    Verdict("not run", note),
                    status=note,
                )
            )
    done_names = {s.name for s in sections if s.status == "done"}
    not_run = []
    for item in NOT_RUN:
        match = sorted(n for n in done_names if any(h in n for h in item.hint))
        known = sorted(n for n in EXPERIMENTS if any(h in n for h in item.hint))
        if match:
            where = f"see {', '.join(match)}"
        elif known:  # registered, but left out of this run (``--only``)
            where = f"not in this run: `vicarious reproduce --only {' '.join(known)}`"
        else:
            where = "not run: no experiment reproduces it"
        not_run.append((item.group, item.label, item.paper, where))
    return Report(sections, not_run, quick)


def write_report(out: Path, entries: Sequence[Finalized]) -> Path:
    """Write ``out/report/index.html`` (self-contained) and ``REPORT.md``; return the HTML path."""
    report = build_report(out, entries)
    folder = out / "report"
    render_markdown(report, folder / "REPORT.md")
    return render_html(report, folder / "index.html")
