"""Atomic file writes: write a temporary file in the destination folder, then ``os.replace``.

A killed or failed writer leaves at most a hidden ``.<name>.tmp-*`` file (removed on failure when
the process survives), never a partial file under the real name.
"""

from __future__ import annotations

import contextlib
import os
import secrets
from collections.abc import Iterator
from pathlib import Path

TMP_MARK = ".tmp-"


def temp_name(path: Path) -> Path:
    """A unique hidden sibling of ``path`` with the same suffix (writers choose formats by it)."""
    return path.with_name(f".{path.stem}{TMP_MARK}{os.getpid()}-{secrets.token_hex(3)}"
                          f"{path.suffix}")


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path to write; on success it replaces ``path``, on error it is removed."""
    path = Path(path)
    tmp = temp_name(path)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


def check_writable(folder: Path) -> None:
    """Create ``folder`` (and parents) and prove it is writable by creating and removing a
    temporary file; raises OSError otherwise."""
    folder.mkdir(parents=True, exist_ok=True)
    probe = temp_name(folder / "write-probe.tmp")
    with open(probe, "wb") as fh:
        fh.write(b"muscletrace")
    probe.unlink()
