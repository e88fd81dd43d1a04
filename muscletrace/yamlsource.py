"""Safe YAML loading that remembers where every value came from.

Configuration files (motions, scenes) are parsed with PyYAML's safe composer; the node tree is turned
into plain Python data while the line of every mapping key and sequence item is recorded under its
key path, so validation errors can name ``file:line: key.path: reason``. Duplicate keys are errors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from .errors import UserError

KeyPath = tuple[str | int, ...]


def format_path(path: KeyPath) -> str:
    """``("keys", 1, "pose")`` -> ``"keys[1].pose"``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


@dataclass
class Document:
    """Plain data of a YAML file plus the source line (1-based) of each key path."""

    data: Any
    file: str
    lines: dict[KeyPath, int] = field(default_factory=dict)

    def line(self, path: KeyPath) -> int | None:
        """Line of ``path``, or of its nearest ancestor that has one."""
        path = tuple(path)
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return self.lines.get((), None)

    def error(self, path: KeyPath, reason: str) -> UserError:
        """A :class:`UserError` located at ``path``."""
        return UserError(reason, file=self.file, line=self.line(path), key=format_path(path) or None)


def _build(node: yaml.Node, path: KeyPath, lines: dict[KeyPath, int], file: str) -> Any:
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = yaml.SafeLoader.construct_scalar(_LOADER, key_node) if isinstance(
                key_node, yaml.ScalarNode) else None
            if not isinstance(key, str):
                raise UserError("mapping keys must be plain strings", file=file,
                                line=key_node.start_mark.line + 1, key=format_path(path) or None)
            if key in out:
                raise UserError(f"duplicate key {key!r}", file=file,
                                line=key_node.start_mark.line + 1, key=format_path(path + (key,)))
            lines[path + (key,)] = key_node.start_mark.line + 1
            out[key] = _build(value_node, path + (key,), lines, file)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(item, path + (i,), lines, file) for i, item in enumerate(node.value)]
    return _LOADER.construct_object(node, deep=True)


_LOADER = yaml.SafeLoader("")


def load_yaml(path: str | Path, display: str | None = None) -> Document:
    """Parse ``path`` with the safe loader into a :class:`Document`.

    ``display`` is the file name used in error messages (default: ``path`` as given).
    """
    display = display if display is not None else str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UserError("file not found", file=display) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"cannot read file: {exc}", file=display) from None
    return parse_yaml(text, display)


def parse_yaml(text: str, display: str) -> Document:
    """Parse YAML ``text`` (named ``display`` in errors) into a :class:`Document`."""
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        raise UserError(f"malformed YAML: {exc.problem or exc.context}", file=display,
                        line=line) from None
    except yaml.YAMLError as exc:
        raise UserError(f"malformed YAML: {exc}", file=display) from None
    lines: dict[KeyPath, int] = {}
    if node is None:
        return Document(None, display, lines)
    try:
        data = _build(node, (), lines, display)
    except yaml.constructor.ConstructorError as exc:
        mark = exc.problem_mark
        raise UserError(f"unsupported YAML value: {exc.problem}", file=display,
                        line=mark.line + 1 if mark else None) from None
    return Document(data, display, lines)


def is_finite_number(value: Any) -> bool:
    """True for int/float (not bool) values that are finite."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def describe_value(value: Any) -> str:
    """Short description of a wrongly typed value for error messages ("the string 'x'")."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"the boolean {'true' if value else 'false'}"
    if isinstance(value, str):
        return f"the string {value!r}"
    if isinstance(value, (int, float)):
        return f"the number {value}"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return f"a {type(value).__name__}"
