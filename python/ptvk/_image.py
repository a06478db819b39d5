"""Images: linear premultiplied RGBA arrays, sRGB over a background, PNG."""
from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np

from . import _core

Rgb = Sequence[float]


def _rgba(a: Any, what: str = "image") -> np.ndarray:
    if isinstance(a, Image):
        return a.rgba
    arr = np.asarray(a)
    if arr.ndim != 3 or arr.shape[2] != 4:
        raise ValueError(f"{what}: expected an (H, W, 4) RGBA array, got shape {arr.shape}")
    if arr.dtype.kind != "f":
        raise ValueError(f"{what}: expected float RGBA, got dtype {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=np.float32)


class Image:
    """A rendered (or reference) image.

    ``rgba`` is the (H, W, 4) float32 array of linear premultiplied RGBA,
    top row first, as EXR files hold it; ``srgb()`` composites it over the
    background and encodes sRGB bytes as ptvk's PNG writer does. ``stats``
    holds the frame's figures for a render (ms per stage, tets/s, tets per
    class; the keys of ``ptvk render``'s report), None otherwise.
    """

    def __init__(self, rgba: np.ndarray, background: Rgb = (1.0, 1.0, 1.0), stats: dict[str, Any] | None = None):
        self.rgba = _rgba(rgba)
        self.background = tuple(float(c) for c in background)
        self.stats = stats

    @property
    def width(self) -> int:
        return int(self.rgba.shape[1])

    @property
    def height(self) -> int:
        return int(self.rgba.shape[0])

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(self.rgba.shape)

    def srgb(self, background: Rgb | None = None) -> np.ndarray:
        """(H, W, 3) uint8: over ``background`` (linear RGB; the scene's by default), sRGB encoded."""
        return _core.srgb8(self.rgba, list(background or self.background))

    def png(self, background: Rgb | None = None) -> bytes:
        """The PNG file ``ptvk render -o x.png`` would write, as bytes."""
        return _core.encode_png(self.rgba, list(background or self.background))

    def _repr_png_(self) -> bytes:  # Jupyter
        return self.png()

    def save(self, path: str | os.PathLike[str], background: Rgb | None = None) -> None:
        """Writes .exr (linear premultiplied float RGBA) or .png (sRGB over the background)."""
        _core.write_image(os.fspath(path), self.rgba, list(background or self.background))

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        return self.rgba if dtype is None else self.rgba.astype(dtype)

    def __repr__(self) -> str:
        return f"ptvk.Image({self.width}x{self.height})"


def read_exr(path: str | os.PathLike[str]) -> Image:
    """An EXR file (as ``ptvk render`` and ``ptvk reference`` write them)."""
    return Image(_core.read_exr(os.fspath(path)))
