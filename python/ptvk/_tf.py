"""Transfer functions: control points, matplotlib colour maps, ParaView presets.

ptvk's transfer function is piecewise linear: scalar -> linear RGB colour and
extinction tau per world unit (README, "Scene files"). Colour maps from
matplotlib and ParaView give sRGB-encoded colours (what they display); they
are decoded to linear RGB here, because ptvk composites in linear light and
encodes sRGB only when it writes a PNG.
"""
from __future__ import annotations

import json
import os
from typing import Any, Callable, Iterable, Sequence

import numpy as np

# An opacity of 1 would be infinite extinction; ParaView-style opacities are
# capped just below it.
_MAX_OPACITY = 1.0 - 1e-6


def srgb_to_linear(c: Any) -> np.ndarray:
    """The sRGB decoding curve (IEC 61966-2-1), elementwise."""
    c = np.clip(np.asarray(c, dtype=np.float64), 0.0, 1.0)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _curve(curve: float | Sequence[tuple[float, float]] | Callable[[np.ndarray], Any], what: str):
    """A constant, (s, value) pairs (piecewise linear, sorted by s) or a callable
    of s, as a function of an array of s, and the curve's own break points."""
    if callable(curve):
        return (lambda s: np.asarray(curve(s), dtype=np.float64) * np.ones_like(s)), []
    if np.isscalar(curve):
        v = float(curve)  # type: ignore[arg-type]
        return (lambda s: np.full_like(s, v)), []
    pts = np.asarray(curve, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) == 0:
        raise ValueError(f"{what}: expected a number, a callable or (s, value) pairs, got shape {pts.shape}")
    if np.any(np.diff(pts[:, 0]) < 0):
        raise ValueError(f"{what}: the s values must not decrease")
    return (lambda s: np.interp(s, pts[:, 0], pts[:, 1])), list(pts[:, 0])


class TransferFunction:
    """Piecewise-linear control points ``(s, (r, g, b), tau)`` as in scene files.

    ``domain`` is "normalized" (s in [0, 1] of the mesh's scalar range) or
    "data" (s in the scalar's units). Validation (sorted s, finite, tau >= 0)
    is the scene reader's, when a renderer takes it.
    """

    def __init__(self, points: Iterable[Any], *, domain: str = "normalized", opacity_scale: float = 1.0,
                 resolution: int = 256) -> None:
        self.points: list[dict[str, Any]] = []
        for i, p in enumerate(points):
            if isinstance(p, dict):
                self.points.append(dict(p))
                continue
            try:
                s, color, tau = p
                self.points.append({"s": float(s), "color": [float(c) for c in color], "tau": float(tau)})
            except (TypeError, ValueError) as e:
                raise ValueError(f"transfer function point {i}: expected (s, (r, g, b), tau), got {p!r}") from e
        self.domain = domain
        self.opacity_scale = float(opacity_scale)
        self.resolution = int(resolution)

    def to_dict(self) -> dict[str, Any]:
        """The scene file's ``transfer_function`` object."""
        return {"domain": self.domain, "resolution": self.resolution, "opacity_scale": self.opacity_scale,
                "points": [dict(p) for p in self.points]}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "TransferFunction":
        return cls(d.get("points", []), domain=d.get("domain", "normalized"),
                   opacity_scale=d.get("opacity_scale", 1.0), resolution=d.get("resolution", 256))

    def __repr__(self) -> str:
        return f"ptvk.TransferFunction({len(self.points)} points, domain={self.domain!r})"

    # ------------------------------------------------------------ colour maps
    @classmethod
    def from_colormap(cls, name: str, tau: float | Sequence[tuple[float, float]] | Callable[[np.ndarray], Any] = 1.0,
                      *, samples: int = 32, opacity_scale: float = 1.0, resolution: int = 256) -> "TransferFunction":
        """A matplotlib colour map by name (``"viridis"``) sampled at ``samples``
        evenly spaced s in [0, 1] (normalized domain), plus the break points of
        the extinction curve ``tau``: a constant, (s, tau) pairs or a callable
        of s."""
        try:
            import matplotlib  # noqa: PLC0415 (optional dependency)
        except ImportError as e:
            raise ImportError("TransferFunction.from_colormap needs matplotlib (pip install matplotlib)") from e
        try:
            cmap = matplotlib.colormaps[name]
        except KeyError as e:
            raise ValueError(f"'{name}' is not a matplotlib colour map") from e
        if samples < 2:
            raise ValueError("samples must be at least 2")
        tau_of, breaks = _curve(tau, "tau")
        s = np.unique(np.concatenate([np.linspace(0.0, 1.0, samples), np.clip(breaks, 0.0, 1.0)]))
        rgb = srgb_to_linear(np.asarray(cmap(s))[:, :3])
        taus = tau_of(s)
        return cls([(float(a), tuple(float(x) for x in c), float(t)) for a, c, t in zip(s, rgb, taus)],
                   domain="normalized", opacity_scale=opacity_scale, resolution=resolution)

    @classmethod
    def from_paraview(cls, preset: str | os.PathLike[str] | dict[str, Any] | list[Any], *, name: str | None = None,
                      unit_distance: float = 1.0, tau: float | None = None, rescale: bool = True,
                      subdivide: int = 8, resolution: int = 256) -> "TransferFunction":
        """A colour-map preset as ParaView exports it (JSON: a list of presets,
        or one): ``RGBPoints`` [x, r, g, b, ...] and, if present, the opacity
        ``Points`` [x, opacity, midpoint, sharpness, ...].

        Opacity o per ``unit_distance`` (ParaView's "scalar opacity unit
        distance") becomes extinction tau = -ln(1 - o) / unit_distance, so a
        slab of that thickness has that opacity. Without opacity points the
        extinction is ``tau`` (default 1). Colours (and opacities) are
        interpolated between the preset's points in sRGB (ParaView's "RGB"
        colour space), ``subdivide`` pieces per interval, and each sub-point
        decoded to linear RGB (and converted to tau); ptvk interpolates
        linearly between the sub-points.
        ``rescale`` maps the preset's x range to [0, 1] of the mesh's scalar
        range (as ParaView applies a preset); else x is in data units.
        """
        p = _paraview_preset(preset, name)
        where = f"ParaView preset '{p.get('Name', '?')}'"
        rgb = np.asarray(p.get("RGBPoints", []), dtype=np.float64)
        if rgb.ndim != 1 or len(rgb) < 8 or len(rgb) % 4:
            raise ValueError(f"{where}: RGBPoints must hold at least two [x, r, g, b] quadruples")
        rgb = rgb.reshape(-1, 4)
        if np.any(np.diff(rgb[:, 0]) < 0):
            raise ValueError(f"{where}: RGBPoints x values must not decrease")
        if not unit_distance > 0:
            raise ValueError("unit_distance must be positive")
        breaks = list(rgb[:, 0])
        if "Points" in p:
            op = np.asarray(p["Points"], dtype=np.float64)
            if op.ndim != 1 or len(op) < 4 or len(op) % 4:
                raise ValueError(f"{where}: Points must hold [x, opacity, midpoint, sharpness] quadruples")
            op = op.reshape(-1, 4)
            for i, (_, _, mid, sharp) in enumerate(op):
                if abs(mid - 0.5) > 1e-9 or abs(sharp) > 1e-9:
                    raise ValueError(f"{where}: Points[{i}] has midpoint {mid:g}, sharpness {sharp:g}; only the "
                                     "linear ramp (midpoint 0.5, sharpness 0) is piecewise linear as ptvk's TF is")
            if np.any(np.diff(op[:, 0]) < 0):
                raise ValueError(f"{where}: Points x values must not decrease")
            # ParaView's opacity is linear between its points; the extinction
            # that gives it is not, so it is taken at every sub-point.
            tau_of = lambda s: -np.log1p(-np.clip(np.interp(s, op[:, 0], op[:, 1]), 0.0, _MAX_OPACITY)) / unit_distance  # noqa: E731,E501
            breaks += list(op[:, 0])
        else:
            tau_of = lambda s: np.full_like(s, 1.0 if tau is None else float(tau))  # noqa: E731
        # Sub-points between the colour points: sRGB-linear interpolation is
        # not linear in linear RGB.
        xs = [rgb[0, 0]]
        for a, b in zip(rgb[:-1, 0], rgb[1:, 0]):
            xs.extend(np.linspace(a, b, max(1, subdivide) + 1)[1:])
        s = np.unique(np.concatenate([xs, breaks]))
        srgb = np.stack([np.interp(s, rgb[:, 0], rgb[:, k]) for k in (1, 2, 3)], axis=1)
        lin, t = srgb_to_linear(srgb), tau_of(s)
        lo, hi = float(rgb[0, 0]), float(rgb[-1, 0])
        if rescale:
            span = hi - lo if hi > lo else 1.0
            s = (s - lo) / span
        return cls([(float(a), tuple(float(x) for x in c), float(v)) for a, c, v in zip(s, lin, t)],
                   domain="normalized" if rescale else "data", resolution=resolution)


def _paraview_preset(preset: Any, name: str | None) -> dict[str, Any]:
    if isinstance(preset, (str, os.PathLike)):
        path = os.fspath(preset)
        with open(path, encoding="utf-8") as f:  # OSError names the file
            try:
                preset = json.load(f)
            except json.JSONDecodeError as e:
                raise ValueError(f"{path}:{e.lineno}: invalid JSON: {e.msg}") from e
    presets = preset if isinstance(preset, list) else [preset]
    if not presets or not all(isinstance(p, dict) for p in presets):
        raise ValueError("a ParaView preset file holds a JSON object or a list of them")
    if name is None:
        return presets[0]
    for p in presets:
        if p.get("Name") == name:
            return p
    raise ValueError(f"no preset named '{name}' (available: {', '.join(str(p.get('Name')) for p in presets)})")


def _as_tf_dict(tf: Any) -> dict[str, Any]:
    if isinstance(tf, TransferFunction):
        return tf.to_dict()
    if isinstance(tf, dict):
        return tf
    raise ValueError(f"expected a ptvk.TransferFunction or a dict, got {type(tf).__name__}")

