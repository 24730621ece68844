"""Fields of the configuration dataclasses: each carries its meaning, unit and allowed
range, and the checks and parsing that use them.

The ground floor of the configuration: scene parameter classes and the solver
settings both declare their fields with :func:`spec`; :func:`validate` checks an
instance, :func:`parse_value` turns command-line text into the field's type, and every
bad value raises :class:`ConfigError` with one line naming the field and its range.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import field
from typing import Any


class ConfigError(ValueError):
    """Invalid input; the message names the field, the value and the allowed range."""


def spec(default: Any, doc: str, unit: str = "1", *, lo: float | None = None,
         hi: float | None = None, lo_open: bool = False, choices: tuple | None = None,
         optional: bool = False):
    """A dataclass field with its documentation, unit and allowed range."""
    meta = dict(doc=doc, unit=unit, lo=lo, hi=hi, lo_open=lo_open, choices=choices,
                optional=optional)
    return field(default=default, metadata=meta)


def allowed_text(meta: dict) -> str:
    """Human-readable allowed range of a field, e.g. '(0, 10] m'."""
    if meta["choices"] is not None:
        return "one of " + ", ".join(str(c) for c in meta["choices"])
    lo, hi = meta["lo"], meta["hi"]
    left = "(" if meta["lo_open"] else "["
    text = f"{left}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"
    return text + ("" if meta["unit"] == "1" else f" {meta['unit']}")


def _check_value(name: str, value: Any, meta: dict) -> None:
    where = f"field '{name}' = {value!r}"
    if value is None:
        if meta["optional"]:
            return
        raise ConfigError(f"{where}: a value is required, {allowed_text(meta)}")
    if meta["choices"] is not None:
        if value not in meta["choices"]:
            raise ConfigError(f"{where}: must be {allowed_text(meta)}")
        return
    values = value if isinstance(value, tuple) else (value,)
    if isinstance(value, tuple) and not value:
        raise ConfigError(f"{where}: must not be empty; each entry in {allowed_text(meta)}")
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ConfigError(f"{where}: must be a number in {allowed_text(meta)}")
        if not math.isfinite(v):
            raise ConfigError(f"{where}: must be finite, in {allowed_text(meta)}")
        lo, hi = meta["lo"], meta["hi"]
        below = lo is not None and (v <= lo if meta["lo_open"] else v < lo)
        if below or (hi is not None and v > hi):
            raise ConfigError(f"{where}: must be in {allowed_text(meta)}")


def validate(obj: Any) -> Any:
    """Check every field of a config dataclass against its metadata; return ``obj``."""
    for f in dataclasses.fields(obj):
        if "doc" in f.metadata:
            _check_value(f.name, getattr(obj, f.name), f.metadata)
    return obj


def describe(cls: type) -> list[tuple[str, Any, str, str, str]]:
    """(name, default, unit, allowed range, meaning) of every documented field."""
    return [(f.name, f.default, f.metadata["unit"], allowed_text(f.metadata), f.metadata["doc"])
            for f in dataclasses.fields(cls) if "doc" in f.metadata]


def parse_value(text: str, default: Any, name: str, meta: dict, *, integer: bool = False) -> Any:
    """Convert a CLI string to the type of the field (``integer``: an int field)."""
    if not isinstance(text, str):
        if integer and isinstance(text, float) and text.is_integer():
            return int(text)
        return text
    t = text.strip()
    try:
        if t.lower() in ("", "none", "null") and meta["optional"]:
            return None
        if integer:
            return int(t)
        if isinstance(default, bool) or meta["choices"] == (True, False):
            if t.lower() in ("true", "1", "yes", "on"):
                return True
            if t.lower() in ("false", "0", "no", "off"):
                return False
            raise ValueError
        if isinstance(default, tuple):
            return tuple(float(v) for v in t.split(",") if v.strip())
        if isinstance(default, int) and not isinstance(default, bool):
            return int(t)
        if isinstance(default, str):
            return t
        if meta["choices"] is not None and all(isinstance(c, str) for c in meta["choices"]):
            return t
        if meta["choices"] is not None and all(isinstance(c, int) for c in meta["choices"]):
            return int(t)
        return float(t)
    except ValueError:
        raise ConfigError(f"field '{name}' = {text!r}: cannot be read as a value in "
                          f"{allowed_text(meta)}") from None
