"""Figures of the reproductions, drawn with matplotlib (Agg: no display needed)."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from vicarious.fileio import atomic_path

__all__ = ["plot_comparison"]


def _number(value: float) -> str:
    """A value as a reader wants it on a chart: 3,496, 84.3, 0.57."""
    if abs(value) >= 1000:
        return f"{value:,.0f}"
    return f"{value:.1f}" if abs(value) >= 10 else f"{value:.3g}"


def plot_comparison(path: str, title: str, rows: list[tuple[str, float, float]]) -> None:
    """Ours beside the paper's, one bar per quantity, each scaled to the paper's value.

    Each bar is labelled with both numbers, beside its end; the paper's level is the
    dashed line at 1, and the key sits above the bars, where it covers none.

    Args:
        path: The PNG to write.
        title: The figure's title.
        rows: (label, paper, ours) triples; the bars show ours / paper (1 = equal).
    """
    height = 1.6 + 0.4 * len(rows)
    fig, ax = plt.subplots(figsize=(8.0, height), dpi=100)
    ys = list(range(len(rows)))
    ratios = [ours / paper if paper else float("nan") for _, paper, ours in rows]
    ax.barh(ys, ratios, color="tab:blue", label="ours ÷ paper")
    ax.axvline(1.0, color="tab:red", linestyle="--", label="the paper's value")
    top = max([1.0, *(r for r in ratios if math.isfinite(r))])
    for y, ratio, (_, paper, ours) in zip(ys, ratios, rows, strict=True):
        ax.annotate(
            f"ours {_number(ours)}, paper {_number(paper)}",
            (max(ratio, 0.0) if math.isfinite(ratio) else 0.0, y),
            xytext=(4, 0),
            textcoords="offset points",
            va="center",
            fontsize=8,
            color="black",
        )
    ax.set_xlim(0, top * 1.6)  # room for the labels beside the longest bar
    ax.set_yticks(ys, [label for label, _, _ in rows], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("ours ÷ paper (1 = the paper's value)")
    ax.set_title(title, fontsize=10, pad=22)  # the key sits between the title and the bars
    ax.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=2, frameon=False)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
