"""The on-disk cache of things built from the body or a motion (rest skins, skin bindings and bone
grids, prop simulations): ``$XDG_CACHE_HOME/muscletrace`` (default ``~/.cache/muscletrace``).

Files are ``.npz`` archives named by a hash of everything they depend on, written atomically; a
file that is missing, unreadable or from another version only costs a rebuild.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np

log = logging.getLogger(__name__)


def cache_dir() -> Path:
    """``$XDG_CACHE_HOME/muscletrace`` (default ``~/.cache/muscletrace``)."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "muscletrace"


def load_cached(path: Path) -> dict | None:
    """The arrays of a cache file, or None when it is missing or unreadable."""
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except (OSError, ValueError, EOFError):
        return None


def save_cached(path: Path, arrays: dict, stale: str | None = None) -> None:
    """Write a cache file atomically (a failure to write only costs a rebuild next time), and
    remove the files matching the glob ``stale`` (older versions of it) beside it."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)
        os.replace(tmp, path)
        for old in path.parent.glob(stale) if stale else ():
            if old != path:
                old.unlink(missing_ok=True)
    except OSError as exc:  # pragma: no cover - read-only cache
        log.warning("could not write the cache file %s: %s", path, exc)


__all__ = ["cache_dir", "load_cached", "save_cached"]
