# SPDX-License-Identifier: MIT
# The types of the rotviz package (python/rotviz/__init__.py); the docstrings are there.
import os
from collections.abc import Iterator, Sequence
from typing import Any, Literal, overload

import numpy as np
import numpy.typing as npt

__version__: str

Numbers = Sequence[float] | npt.ArrayLike
Scene = str | os.PathLike[str] | None
Angle = float | str

class UsageError(ValueError): ...
class EnvironmentError(OSError): ...  # noqa: A001

class Figure(np.ndarray):
    scene_text: str
    flags: str
    alt_text: str
    def png(self) -> bytes: ...
    def save(self, path: str | os.PathLike[str]) -> None: ...
    def _repr_png_(self) -> bytes: ...

class VectorFigure(bytes):
    format: str
    alt_text: str
    def save(self, path: str | os.PathLike[str]) -> None: ...
    def _repr_svg_(self) -> str | None: ...

class Analysis:
    """`rotviz analyze --json`'s object: every key an attribute and an item; vectors and matrices
    numpy arrays (quaternion in the order w, x, y, z), rotvec in radians and rotvec_deg."""
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, key: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...
    def json(self) -> str: ...

def analyze(matrix: Numbers | None = None, axis: Numbers | None = None, angle_deg: Angle | None = None,
            angle_rad: Angle | None = None, quaternion: Numbers | None = None, gibbs: Numbers | None = None,
            euler: str | tuple[str, Sequence[Angle]] | None = None, point: Numbers | None = None,
            rotvec: Numbers | None = None, tolerance: float | None = None,
            nearest_rotation: bool = False, rotvec_deg: Numbers | None = None,
            factors: Sequence[dict[str, Any]] | None = None) -> Analysis: ...
def compose(*factors: dict[str, Any], point: Numbers | None = None, tolerance: float | None = None,
            nearest_rotation: bool = False) -> Analysis: ...

@overload
def render(scene: Scene = None, *, width: int | None = None, height: int | None = None,
           supersample: int | None = None, theme: Literal["light", "dark"] | None = None, transparent: bool = False,
           colorblind: bool = False, azimuth: float | None = None, elevation: float | None = None,
           projection: Literal["orthographic", "perspective"] | None = None,
           body: Literal["standard", "reference_box"] | None = None, no_overlay: bool = False,
           no_labels: bool = False, label_font: str | None = None,
           vector_decoration: Literal["plain", "arrow", "bold"] | None = None, point: Numbers | None = None,
           allow_path: str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None,
           matrix: Numbers | None = None, axis: Numbers | None = None, angle_deg: Angle | None = None,
           angle_rad: Angle | None = None, quaternion: Numbers | None = None, gibbs: Numbers | None = None,
           euler: str | tuple[str, Sequence[Angle]] | None = None, rotvec: Numbers | None = None,
           rotvec_deg: Numbers | None = None, nearest_rotation: bool = False,
           gl: Literal["auto", "egl", "osmesa"] | None = None, format: Literal["png"] = "png") -> Figure: ...
@overload
def render(scene: Scene = None, *, width: int | None = None, height: int | None = None,
           supersample: int | None = None, theme: Literal["light", "dark"] | None = None, transparent: bool = False,
           colorblind: bool = False, azimuth: float | None = None, elevation: float | None = None,
           projection: Literal["orthographic", "perspective"] | None = None,
           body: Literal["standard", "reference_box"] | None = None, no_overlay: bool = False,
           no_labels: bool = False, label_font: str | None = None,
           vector_decoration: Literal["plain", "arrow", "bold"] | None = None, point: Numbers | None = None,
           allow_path: str | os.PathLike[str] | Sequence[str | os.PathLike[str]] | None = None,
           matrix: Numbers | None = None, axis: Numbers | None = None, angle_deg: Angle | None = None,
           angle_rad: Angle | None = None, quaternion: Numbers | None = None, gibbs: Numbers | None = None,
           euler: str | tuple[str, Sequence[Angle]] | None = None, rotvec: Numbers | None = None,
           rotvec_deg: Numbers | None = None, nearest_rotation: bool = False,
           gl: Literal["auto", "egl", "osmesa"] | None = None, format: Literal["pdf", "svg", "eps"]) -> VectorFigure: ...

@overload
def animate(scene: Scene = None, output: None = None, *, frames_count: int | None = None, fps: float | None = None,
            path: Literal["geodesic", "cayley"] | None = None, easing: Literal["linear", "ease-in-out"] | None = None,
            frames: str | tuple[int | None, int | None] | None = None, shard: str | None = None,
            shard_layout: Literal["interleaved", "contiguous"] | None = None, resume: bool = False,
            video: str | os.PathLike[str] | None = None, format: Literal["png"] | None = None, quiet: bool = True,
            **figure: Any) -> Iterator[npt.NDArray[np.uint8]]: ...
@overload
def animate(scene: Scene, output: str | os.PathLike[str], *, frames_count: int | None = None,
            fps: float | None = None, path: Literal["geodesic", "cayley"] | None = None,
            easing: Literal["linear", "ease-in-out"] | None = None,
            frames: str | tuple[int | None, int | None] | None = None, shard: str | None = None,
            shard_layout: Literal["interleaved", "contiguous"] | None = None, resume: bool = False,
            video: str | os.PathLike[str] | None = None, format: Literal["png", "pdf", "svg"] | None = None,
            quiet: bool = True, **figure: Any) -> dict[str, Any]: ...

def compare(expected: str | os.PathLike[str] | npt.ArrayLike, actual: str | os.PathLike[str] | npt.ArrayLike, *,
            max_delta: int = 0, max_pixels: float | str = 0, max_rms: float | None = None) -> dict[str, Any]: ...

def load_png(path: str | os.PathLike[str]) -> npt.NDArray[np.uint8]: ...
