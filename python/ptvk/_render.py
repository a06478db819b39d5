"""The renderer: a scene (file or dict) set up once, rendering many cameras."""
from __future__ import annotations

import json
import os
from typing import Any, Mapping, Sequence

from . import _core
from ._image import Image
from ._mesh import Mesh
from ._tf import TransferFunction, _as_tf_dict

# What a scene dict needs for a mesh when the mesh is given as an object:
# a valid mesh source that is never generated (RenderSetup uses the mesh given).
_MESH_GIVEN = {"generator": {"type": "grid", "cells": [1, 1, 1]}}


def look_at(eye: Sequence[float], target: Sequence[float], up: Sequence[float] = (0.0, 1.0, 0.0), *,
            fov_y_deg: float = 40.0, projection: str = "perspective", **keys: Any) -> dict[str, Any]:
    """A camera dict with the scene file's keys (``near``, ``far``, ``ortho_height`` may follow)."""
    return {"projection": projection, "eye": list(map(float, eye)), "target": list(map(float, target)),
            "up": list(map(float, up)), "fov_y_deg": float(fov_y_deg), **keys}


def _override(key: str, value: Any) -> str:
    """``--set key=value``: the value as JSON, which the scene reader parses."""
    return f"{key}={json.dumps(value)}"


class Renderer:
    """Projected Tetrahedra for one scene: created once (device, mesh upload,
    pipelines), then ``render()`` any number of cameras.

    ``scene`` is a scene file or a dict with exactly the scene file's keys
    and strictness (a dict's relative paths resolve against the current
    directory, then the data roots). ``overrides`` (``{"render.colouring": "average"}``) and
    keyword arguments with ``__`` for the dots (``render__colouring=...``)
    are ``--set``. ``mesh`` (a :class:`Mesh`, a path, a pyvista or meshio
    mesh) replaces the scene's mesh; ``tf`` (a :class:`TransferFunction` or
    dict) its transfer function; a dict scene may then leave them out.
    ``data`` adds data roots (``--data``; ``$PTVK_DATA`` is read too),
    ``device`` picks the Vulkan device (``--device``) and ``validate`` turns
    the validation layer on, any message failing the call (``--validate``).

    Bad scenes and meshes raise ValueError (OSError for unreadable files)
    with the CLI's messages; device failures RuntimeError. The GIL is
    released while the device (or the reference) works.
    """

    def __init__(self, scene: str | os.PathLike[str] | Mapping[str, Any], mesh: Any = None, tf: Any = None, *,
                 overrides: Mapping[str, Any] | None = None, data: str | os.PathLike[str] | Sequence[Any] | None = None,
                 device: str = "", validate: bool = False, **kw_overrides: Any) -> None:
        sets = [_override(k, v) for k, v in (overrides or {}).items()]
        sets += [_override(k.replace("__", "."), v) for k, v in kw_overrides.items()]
        if tf is not None:
            sets.append(_override("transfer_function", _as_tf_dict(tf)))
        self._mesh = Mesh.of(mesh) if mesh is not None else None
        roots = [] if data is None else [data] if isinstance(data, (str, os.PathLike)) else list(data)
        roots = [os.fspath(r) for r in roots]
        if isinstance(scene, Mapping):
            d = dict(scene)
            if self._mesh is not None:
                d.setdefault("mesh", _MESH_GIVEN)
            if tf is not None:
                d.setdefault("transfer_function", _as_tf_dict(tf))
            self._core = _core.Renderer.create(None, json.dumps(d), "<scene dict>", os.getcwd(), sets, roots,
                                               self._mesh._core if self._mesh else None, device, validate)
        else:
            path = os.fspath(scene)
            self._core = _core.Renderer.create(path, "", path, "", sets, roots,
                                               self._mesh._core if self._mesh else None, device, validate)
        self._info = json.loads(self._core.info())
        if self._mesh is not None:
            self._info["mesh"]["source"] = self._mesh.name
        self.last_stats: dict[str, Any] | None = None

    # ------------------------------------------------------------------ info
    @property
    def info(self) -> dict[str, Any]:
        """Device, device memory by purpose, mesh, size, colouring, sort, passes."""
        return dict(self._info)

    @property
    def width(self) -> int:
        return int(self._info["size"][0])

    @property
    def height(self) -> int:
        return int(self._info["size"][1])

    @property
    def background(self) -> tuple[float, float, float]:
        return tuple(self._info["background"])  # type: ignore[return-value]

    @property
    def frames(self) -> int:
        """The scene's frame count: glTF animation keyframes, else 1."""
        return int(self._info["frames"])

    @property
    def mesh(self) -> Mesh:
        """The mesh this renderer draws (loaded, generated or given), as a copy."""
        return self._mesh if self._mesh is not None else Mesh(self._core.mesh(), self._info["mesh"]["source"])

    def memory(self) -> dict[str, Any]:
        """Device bytes by purpose and per tet, now."""
        return json.loads(self._core.info())["memory"]

    # ----------------------------------------------------------------- frames
    @staticmethod
    def _camera(camera: Mapping[str, Any] | None) -> str | None:
        return None if camera is None else json.dumps(dict(camera))

    def render(self, camera: Mapping[str, Any] | None = None, *, angle: float | None = None, frame: int = 0,
               frames: int | None = None, moving: bool = False) -> Image:
        """One frame: ``camera`` a dict of scene camera keys (see :func:`look_at`;
        ``frame`` then picks a view on its orbit), or ``angle`` degrees about
        the scene camera's orbit axis, or frame ``frame`` of ``frames`` of the
        scene (its orbit, or its glTF camera and animation), as
        ``ptvk render --frames`` takes them. ``moving`` tells an adaptive
        sorter the camera is moving. Returns an :class:`Image` whose ``stats``
        is the frame's report dict."""
        rgba, stats = self._core.render(self._camera(camera), angle, frame, frames, moving)
        self.last_stats = json.loads(stats)
        return Image(rgba, self.background, self.last_stats)

    def reference(self, camera: Mapping[str, Any] | None = None, *, angle: float | None = None, frame: int = 0,
                  frames: int | None = None, supersample: int = 1, threads: int = 0) -> Image:
        """The exact CPU reference (double-precision ray integration, exact for
        the piecewise-linear TF) for the same camera choices as :meth:`render`."""
        return Image(self._core.reference(self._camera(camera), angle, frame, frames, supersample, threads),
                     self.background)

    def set_transfer_function(self, tf: TransferFunction | Mapping[str, Any]) -> None:
        """Replaces the transfer function; only the 1D TF texture is re-uploaded."""
        self._core.set_transfer_function(json.dumps(_as_tf_dict(dict(tf) if isinstance(tf, Mapping) else tf)))

    # --------------------------------------------------------------- lifetime
    def close(self) -> None:
        """Frees the device and everything on it now (later calls raise RuntimeError)."""
        self._core.close()

    def __enter__(self) -> "Renderer":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        i = self._info
        return (f"ptvk.Renderer({i['mesh']['tets']} tets, {self.width}x{self.height}, {i['colouring']}, "
                f"sort {i['sort']}, on {i['device']['name']})")
