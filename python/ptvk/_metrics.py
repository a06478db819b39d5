"""The metrics of ``ptvk diff`` and the rows of ``ptvk bench``."""
from __future__ import annotations

import json
import os
from typing import Any

from ._image import Image, Rgb, _rgba
from . import _core


def _finite(d: dict[str, Any]) -> dict[str, Any]:
    return {k: float(v) if v in ("inf", "-inf") else v for k, v in d.items()}


def diff(a: Any, b: Any, background: Rgb = (1.0, 1.0, 1.0)) -> dict[str, dict[str, float]]:
    """RMSE, PSNR, max and mean absolute error, the fraction of pixels above
    1/255 and the non-finite pixel count, on linear premultiplied RGBA
    (``"linear"``) and on sRGB over ``background`` (``"srgb"``): the figures
    ``ptvk diff`` prints (its background default is white too)."""
    m = json.loads(_core.compare(_rgba(a, "a"), _rgba(b, "b"), list(background)))
    return {space: _finite(v) for space, v in m.items()}


def false_colour(a: Any, b: Any, scale: float = 10.0) -> Image:
    """Where the error is: ``ptvk diff --false-colour`` (|a - b| * scale through an
    error ramp; NaN/Inf magenta), as an opaque image."""
    return Image(_core.false_colour(_rgba(a, "a"), _rgba(b, "b"), float(scale)), (0.0, 0.0, 0.0))


def _flatten(row: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in row.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[prefix + k] = float(v) if v in ("inf", "-inf") else v
    return out


def load_bench(path: str | os.PathLike[str], *, flat: bool = True) -> list[dict[str, Any]]:
    """The rows of a ``ptvk bench`` sweep (its ``results.json``, or the folder
    holding it): one dict per configuration and view. ``flat`` turns the
    nested figures into dotted keys (``"ms.total"``, ``"linear.rmse"``), so
    ``pandas.DataFrame(rows)`` gives one column each."""
    p = os.fspath(path)
    if os.path.isdir(p):
        p = os.path.join(p, "results.json")
    with open(p, encoding="utf-8") as f:
        results = json.load(f)
    if not isinstance(results, dict) or not isinstance(results.get("rows"), list):
        raise ValueError(f"{p}: not a ptvk bench results.json (no 'rows' list)")
    return [_flatten(r) if flat else r for r in results["rows"]]
