"""Numbers as the JSON reports (``inspect --json``) write them: lengths and positions to the
micrometre, other quantities to six significant digits, never a negative zero."""

from __future__ import annotations


def significant(x: float, digits: int = 6) -> float:
    """``x`` to ``digits`` significant digits (volumes, scales, areas, energies)."""
    return float(f"{x:.{digits}g}")


def metres(x: float) -> float:
    """A length or coordinate (m) to the micrometre, and no negative zero."""
    return round(float(x), 6) + 0.0


def point(p) -> list[float]:
    """A point's coordinates (m) to the micrometre."""
    return [metres(c) for c in p]


__all__ = ["metres", "point", "significant"]
