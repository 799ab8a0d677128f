"""Cells and rows shared by the tables of ``make_tables.py`` and the modules it calls."""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence

from analysis.grouping import Group


def fmt(value: Optional[float], digits: int = 2) -> str:
    """A number with ``digits`` decimals (no "-0.00"), or N/A."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "N/A"
    text = f"{value:.{digits}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def fmt_ci(value: float, low: float, high: float, n: int, digits: int = 2, of: Optional[int] = None) -> str:
    """``value [low, high]`` over n seeds; no interval below two seeds; ``of``: seeds asked."""
    if not math.isfinite(value):
        return "N/A"
    text = fmt(value, digits)
    if n >= 2 and math.isfinite(low):
        text += f" [{fmt(low, digits)}, {fmt(high, digits)}]"
    if of is not None and n < of:
        return text + f" ({n}/{of} seeds reached)"
    return text if n >= 2 else text + " (1 seed)"


def fmt_p(value: float) -> str:
    """A p-value: two decimals, one significant digit below 0.01 (so a small p does not read 0.00); — for NaN."""
    if not math.isfinite(value):
        return "—"
    return f"{value:.2f}" if value >= 0.01 else f"{value:.1g}"


def fmt_int(value: Optional[float]) -> str:
    """A whole number with thousands separators, or N/A."""
    return "N/A" if value is None or not math.isfinite(value) else f"{int(round(value)):,}"


def fmt_range(values: Sequence[Optional[int]]) -> str:
    """``low-high`` of the known values (one value alone; ``?`` when none is known)."""
    known = sorted({v for v in values if v is not None})
    if not known:
        return "?"
    return f"{known[0]:,}" if len(known) == 1 else f"{known[0]:,}-{known[-1]:,}"


def fmt_success(row: dict[str, Any]) -> str:
    """``rate% (successes/trials) [low%, high%]`` from a row's pooled success fields."""
    return (f"{100 * row['success_rate']:.0f}% ({row['successes']}/{row['trials']}) "
            f"[{100 * row['success_rate_ci_low']:.0f}%, {100 * row['success_rate_ci_high']:.0f}%]")


def markdown_table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A GitHub-flavoured markdown table."""
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(cell.replace("|", "/") for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def seeds_text(seeds: Sequence[int]) -> str:
    """Seeds as ``0, 1, 2``."""
    return ", ".join(str(s) for s in seeds)


def provenance(group: Group) -> dict[str, str]:
    """The row's run directories and the commits they were trained at."""
    return {
        "runs": ";".join(run.name for run in group.runs),
        "commits": ";".join(sorted({run.commit for run in group.runs})),
    }


def several_algorithms(rows: Sequence[dict[str, Any]]) -> bool:
    """Whether the rows hold more than one learning algorithm (their ``algo`` field)."""
    return len({row["algo"] for row in rows if "algo" in row}) > 1


def without_single_algorithm(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The rows without their ``algo`` field when they all share one algorithm (the thesis's
    tables stay as they were when only PPO runs exist)."""
    if several_algorithms(rows):
        return list(rows)
    return [{key: value for key, value in row.items() if key != "algo"} for row in rows]
