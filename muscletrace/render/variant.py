"""Choosing and activating the Mitsuba variant (METHOD.md §4).

``auto`` picks ``cuda_ad_rgb`` where a CUDA GPU works, else ``llvm_ad_rgb`` where a libLLVM >= 16
loads, else ``scalar_rgb`` with a one-line warning that says how to get the fast variant. Dr.Jit
reads ``DRJIT_LIBLLVM_PATH`` once, when it is first imported, so the library is located *before*
``drjit`` is imported: the variable if it names a usable library, else the highest version >= 16
found in the standard places. LLVM 15 and older are never chosen (Debian's libLLVM-15 aborts the
process with "Cannot select fminimum" inside Dr.Jit's code generator).

This module and its siblings in :mod:`muscletrace.render` are the only code that imports mitsuba or
drjit; importing it is cheap, the heavy imports happen in :func:`activate`.
"""

from __future__ import annotations

import glob
import logging
import os
import re
import threading
from pathlib import Path

from ..errors import UserError

log = logging.getLogger(__name__)

VARIANTS = ("auto", "scalar_rgb", "llvm_ad_rgb", "cuda_ad_rgb")
MIN_LLVM = 16
#: where Linux distributions put libLLVM (Debian/Ubuntu multiarch and llvm-N trees, Fedora, ...)
LLVM_GLOBS = (
    "/usr/lib/llvm-*/lib/libLLVM*.so*",
    "/usr/lib/x86_64-linux-gnu/libLLVM*.so*",
    "/usr/lib/aarch64-linux-gnu/libLLVM*.so*",
    "/usr/lib64/libLLVM*.so*",
    "/usr/lib/libLLVM*.so*",
    "/usr/local/lib/libLLVM*.so*",
    "/opt/homebrew/opt/llvm/lib/libLLVM.dylib",
    "/usr/local/opt/llvm/lib/libLLVM.dylib",
)
FAST_VARIANT_HINT = ("install LLVM >= 16 for the much faster llvm_ad_rgb variant "
                     "(e.g. `apt-get install libllvm19`) or set DRJIT_LIBLLVM_PATH")

_lock = threading.Lock()
_active: str | None = None


def llvm_version(path: str | os.PathLike) -> int | None:
    """The LLVM major version in a library's file name (``libLLVM-19.so``, ``libLLVM.so.19.1``,
    ``/usr/lib/llvm-18/lib/libLLVM.so``), or None if the name does not tell."""
    path = str(path)
    name = os.path.basename(path)
    for pattern in (r"libLLVM-(\d+)", r"libLLVM\.so\.(\d+)", r"libLLVM\.(\d+)\.dylib"):
        match = re.search(pattern, name)
        if match:
            return int(match[1])
    match = re.search(r"llvm-(\d+)", path)
    return int(match[1]) if match else None


def find_libllvm(globs: tuple[str, ...] = LLVM_GLOBS) -> str | None:
    """The usable libLLVM with the highest version >= 16 in ``globs``, or None."""
    best: tuple[int, str] | None = None
    for pattern in globs:
        for candidate in sorted(glob.glob(pattern)):
            version = llvm_version(candidate)
            if version is None or version < MIN_LLVM or not os.path.isfile(candidate):
                continue
            if best is None or version > best[0]:
                best = (version, candidate)
    return best[1] if best else None


def configure_libllvm() -> str | None:
    """Point ``DRJIT_LIBLLVM_PATH`` at a usable libLLVM (before drjit is imported); returns it."""
    given = os.environ.get("DRJIT_LIBLLVM_PATH")
    if given:
        version = llvm_version(given)
        if Path(given).is_file() and (version is None or version >= MIN_LLVM):
            return given
        log.warning("ignoring DRJIT_LIBLLVM_PATH=%s (%s)", given,
                    "not a file" if not Path(given).is_file() else f"LLVM {version} < {MIN_LLVM}")
    found = find_libllvm()
    if found:
        os.environ["DRJIT_LIBLLVM_PATH"] = found
    else:
        os.environ.pop("DRJIT_LIBLLVM_PATH", None)
    return found


def activate(requested: str = "auto") -> str:
    """Import mitsuba, select a variant and return its name.

    Raises :class:`UserError` when an explicitly requested variant cannot run here. The import and
    ``set_variant`` run under a lock so that threads cannot race to import mitsuba.
    """
    global _active
    if requested not in VARIANTS:
        raise UserError(f"unknown variant {requested!r} (choose from {', '.join(VARIANTS)})",
                        key="--variant")
    with _lock:
        if _active is not None and requested in ("auto", _active):
            return _active
        if "drjit" not in __import__("sys").modules:
            configure_libllvm()
        import drjit as dr
        import mitsuba as mi

        built = set(mi.variants())
        cuda_ok = "cuda_ad_rgb" in built and _has_backend(dr, "CUDA")
        llvm_ok = "llvm_ad_rgb" in built and _has_backend(dr, "LLVM")
        if requested == "auto":
            if cuda_ok:
                chosen = "cuda_ad_rgb"
            elif llvm_ok:
                chosen = "llvm_ad_rgb"
            else:
                chosen = "scalar_rgb"
                log.warning("no CUDA GPU and no libLLVM >= %d: rendering with the slow scalar_rgb "
                            "variant; %s", MIN_LLVM, FAST_VARIANT_HINT)
        else:
            chosen = requested
            if chosen not in built:
                raise UserError(f"this mitsuba build has no {chosen} variant", key="--variant")
            if chosen == "cuda_ad_rgb" and not cuda_ok:
                raise UserError("cuda_ad_rgb needs a working CUDA GPU and driver; none found "
                                "(use --variant auto)", key="--variant")
            if chosen == "llvm_ad_rgb" and not llvm_ok:
                raise UserError(f"llvm_ad_rgb needs libLLVM >= {MIN_LLVM}; {FAST_VARIANT_HINT}",
                                key="--variant")
        mi.set_variant(chosen)
        _active = chosen
    log.info("mitsuba %s, variant %s%s", mi.__version__, chosen,
             f" (LLVM {os.environ.get('DRJIT_LIBLLVM_PATH')})" if chosen.startswith("llvm") else "")
    return chosen


def _has_backend(dr, name: str) -> bool:
    try:
        return bool(dr.has_backend(getattr(dr.JitBackend, name)))
    except Exception:  # noqa: BLE001 - a broken driver must fall back, not crash
        return False
