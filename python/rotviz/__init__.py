# SPDX-License-Identifier: MIT
"""rotviz for notebooks: the analysis of a 3D rotation, its figures and animations.

    >>> import rotviz
    >>> rotviz.analyze(axis=[0, 0, 1], angle_deg=90)["angle_deg"]
    90.0
    >>> fig = rotviz.render("assets/scenes/cayley_rhombus.toml", width=640, height=360)
    >>> fig.shape, fig.dtype          # a numpy array; a notebook shows it inline
    ((360, 640, 3), dtype('uint8'))
    >>> fig.save("rhombus.png")       # the PNG `rotviz render` writes, remakable by `rotviz scene`

The module runs the command line's own code: `analyze` returns the object `rotviz analyze --json`
prints, `render` draws the pixels `rotviz render` draws, `animate` writes what `rotviz animate`
writes. Bad input raises rotviz.UsageError (a ValueError) and a failing environment (an output
that cannot be written, ffmpeg missing) rotviz.EnvironmentError (an OSError), each with the CLI's
one-line message. One GL context serves the whole process; the GIL is released while drawing.
"""

import os
from pathlib import Path

import numpy as np

from . import _rotviz
from ._rotviz import EnvironmentError, UsageError  # noqa: A004 (rotviz.EnvironmentError is an OSError)

__version__ = _rotviz.__version__
__all__ = ["analyze", "render", "animate", "load_png", "Figure", "UsageError", "EnvironmentError"]


def _numbers(value, name, count=None):
    """A sequence (list, tuple, numpy array, nested rows) as the CLI's comma-separated numbers."""
    if isinstance(value, str):
        return value
    flat = np.asarray(value, dtype=float).ravel()
    if count is not None and flat.size != count:
        raise UsageError(f"{name}: expected {count} numbers, got {flat.size}")
    return ",".join(repr(float(v)) for v in flat)


def _angle(deg, rad, name):
    if deg is not None and rad is not None:
        raise UsageError(f"{name}_deg and {name}_rad both give the angle; give only one")
    if deg is not None:
        return deg if isinstance(deg, str) else f"{float(deg)!r}deg"
    if rad is not None:
        return rad if isinstance(rad, str) else f"{float(rad)!r}rad"
    return None


def _euler(value):
    """'ZYX:30,20,10', or (order, angles) with the angles in degrees (or strings with units)."""
    if value is None or isinstance(value, str):
        return value
    order, angles = value
    return f"{order}:" + ",".join(a if isinstance(a, str) else f"{float(a)!r}deg" for a in angles)


def _rotation_forms(matrix=None, axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None,
                    euler=None, rotvec=None):
    forms = {
        "matrix": None if matrix is None else _numbers(matrix, "matrix", 9),
        "axis": None if axis is None else _numbers(axis, "axis", 3),
        "angle": _angle(angle_deg, angle_rad, "angle"),
        "quaternion": None if quaternion is None else _numbers(quaternion, "quaternion", 4),
        "gibbs": None if gibbs is None else _numbers(gibbs, "gibbs", 3),
        "euler": _euler(euler),
        "rotvec": None if rotvec is None else _numbers(rotvec, "rotvec", 3),
    }
    return {k: v for k, v in forms.items() if v is not None}


def analyze(matrix=None, axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None, euler=None,
            point=None, rotvec=None, tolerance=None, nearest_rotation=False):
    """Every quantity of the notes for one rotation: the dict `rotviz analyze --json` prints.

    Give at most one form of the rotation (none: the reference rotation and point): `matrix` (3×3
    or 9 numbers, row-major), `axis` with `angle_deg` or `angle_rad`, `quaternion` (w, x, y, z),
    `gibbs`, `euler` ("ZYX:30,20,10" or ("ZYX", [30, 20, 10]) in degrees) or `rotvec` (degrees);
    `point` adds the rhombus; `tolerance` and `nearest_rotation` as in the CLI.
    """
    forms = _rotation_forms(matrix, axis, angle_deg, angle_rad, quaternion, gibbs, euler, rotvec)
    if point is not None:
        forms["point"] = _numbers(point, "point", 3)
    if tolerance is not None:
        forms["tolerance"] = repr(float(tolerance))
    return _rotviz.analyze(forms, bool(nearest_rotation))


class Figure(np.ndarray):
    """A rendered figure: a (height, width, 3) or (height, width, 4) uint8 numpy array that also
    keeps the scene text and flags it was drawn from. A notebook displays it inline (_repr_png_);
    save() writes the PNG `rotviz render` writes. Slices and arithmetic give plain arrays."""

    scene_text = ""
    flags = ""

    def __array_finalize__(self, obj):
        self.scene_text = getattr(obj, "scene_text", "")
        self.flags = getattr(obj, "flags", "")

    def __array_wrap__(self, out, context=None, *args):
        return np.asarray(out)  # a computed array is no longer the figure

    def __getitem__(self, key):
        return np.asarray(self)[key]

    def png(self):
        """The PNG bytes, with the text chunks that let `rotviz scene` remake the figure."""
        return _rotviz.encode_png(np.asarray(self), self.scene_text, self.flags)

    def _repr_png_(self):
        return self.png()

    def save(self, path):
        """Writes the PNG to `path` (a temporary file renamed into place, as the CLI does)."""
        path = Path(path)
        data = self.png()
        tmp = path.with_name(f".{path.name}.tmp.{os.getpid()}")
        try:
            with open(tmp, "wb") as f:
                f.write(data)
            os.replace(tmp, path)
        finally:
            if tmp.exists():
                tmp.unlink()


def _flag_args(flags):
    """Keyword arguments as the CLI's flags: no_overlay=True → --no-overlay, axis=[0, 0, 1] →
    --axis=0.0,0.0,1.0, allow_path=[a, b] → --allow-path=a --allow-path=b; False and None are left out."""
    rotation = {k: flags.pop(k) for k in ("matrix", "axis", "angle_deg", "angle_rad", "quaternion", "gibbs",
                                          "euler", "rotvec") if k in flags}
    args = [f"--{k}={v}" for k, v in _rotation_forms(**rotation).items()]
    for key, value in flags.items():
        name = "--" + key.replace("_", "-")
        if value is None or value is False:
            continue
        if value is True:
            args.append(name)
        elif key == "allow_path":
            paths = [value] if isinstance(value, (str, os.PathLike)) else value
            args += [f"{name}={os.fspath(p)}" for p in paths]
        elif key == "point":
            args.append(f"{name}={_numbers(value, 'point', 3)}")
        else:
            args.append(f"{name}={value}")
    return args


def _scene_source(scene):
    """('default' | 'path' | 'text', value): a Path or a string naming a file is a path; a string
    holding a newline or '=' (TOML) is scene text."""
    if scene is None:
        return "default", ""
    if isinstance(scene, os.PathLike):
        return "path", os.fspath(scene)
    if not isinstance(scene, str):
        raise TypeError("scene: expected None, a path or TOML text")
    if "\n" in scene or ("=" in scene and not os.path.exists(scene)):
        return "text", scene
    return "path", scene


def render(scene=None, width=None, height=None, **flags):
    """Draws a figure and returns it as a Figure (a numpy uint8 array, H × W × 3, or × 4 with
    transparent=True).

    `scene`: None (the built-in default figure), a path to a scene file, or TOML text. The other
    keywords are the flags of `rotviz render` with '_' for '-': width, height, supersample, theme,
    transparent, colorblind, azimuth, elevation, projection, body, no_overlay, no_labels, point,
    allow_path, and the rotation (matrix, axis with angle_deg or angle_rad, quaternion, gibbs,
    euler, rotvec). Unknown keywords raise UsageError as unknown flags do.
    """
    if width is not None:
        flags["width"] = int(width)
    if height is not None:
        flags["height"] = int(height)
    kind, value = _scene_source(scene)
    pixels, scene_text, recorded = _rotviz.render(kind, value, _flag_args(flags))
    figure = pixels.view(Figure)
    figure.scene_text, figure.flags = scene_text, recorded
    return figure


def animate(scene=None, output=None, quiet=True, **flags):
    """Runs `rotviz animate` in this process: frames, manifest.json and, with video="clip.mp4",
    the video, exactly as the CLI writes them. `scene` is None or a path (an animation reads its
    scene from a file); `output` is the folder (created when missing). The keywords are the CLI's
    flags with '_' for '-' (frames_count=120, path="cayley", easing="ease-in-out", shard="0/4",
    resume=True, …) and those of render(). Returns the manifest (a dict).

    quiet=False prints the CLI's progress on stderr. Ctrl-C stops after the current frame, keeps
    the complete frames (as SIGINT does in the CLI) and raises KeyboardInterrupt.
    """
    import json

    if output is None:
        raise UsageError("-o: the folder for the frames is required (animate(scene, output=...))")
    if "frames" in flags and not isinstance(flags["frames"], str):
        a, b = flags["frames"]  # a (first, end) pair
        flags["frames"] = f"{'' if a is None else a}:{'' if b is None else b}"
    args = [] if scene is None else [os.fspath(scene)]
    args += [f"--output={os.fspath(output)}"] + _flag_args(flags)
    if quiet:
        args.append("--quiet")
    code = _rotviz.animate(args)
    manifests = sorted(Path(output).glob("manifest*.json"), key=lambda p: p.stat().st_mtime)
    if code == 130:
        raise KeyboardInterrupt("rotviz.animate stopped by SIGINT; the complete frames are listed in the manifest")
    if code != 0:
        raise EnvironmentError(f"rotviz animate stopped (exit code {code})")
    return json.loads(manifests[-1].read_text()) if manifests else {}


def load_png(path):
    """A PNG file as an (H, W, 4) uint8 array (straight RGBA; alpha 255 where opaque)."""
    return _rotviz.load_png(os.fspath(path))
