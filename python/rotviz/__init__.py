# SPDX-License-Identifier: MIT
"""rotviz for notebooks: the analysis of a 3D rotation, its figures and animations.

    >>> import rotviz
    >>> a = rotviz.analyze(axis=[0, 0, 1], angle_deg=90)
    >>> a.angle_deg, a.axis            # numpy arrays: a.matrix (3, 3), a.quaternion (w, x, y, z)
    (90.0, array([0., 0., 1.]))
    >>> rotviz.compose(dict(axis=[1, 0, 0], angle_deg=90), dict(axis=[1, 0, 0], angle_deg=90)).angle_deg
    180.0
    >>> fig = rotviz.render("assets/scenes/cayley_rhombus.toml", width=640, height=360)
    >>> fig.shape, fig.dtype          # a numpy array; a notebook shows it inline
    ((360, 640, 3), dtype('uint8'))
    >>> fig.save("rhombus.png")       # the PNG `rotviz render` writes, remakable by `rotviz scene`
    >>> pdf = rotviz.render("assets/scenes/cayley_rhombus.toml", format="pdf")   # bytes, .alt_text
    >>> frames = list(rotviz.animate(frames_count=10, width=320, height=180))    # arrays
    >>> rotviz.compare(fig, "rhombus.png")["identical"]
    True

The module runs the command line's own code: `analyze` returns the object `rotviz analyze --json`
prints (as an Analysis with numpy arrays; to_dict() is the JSON object itself), `render` draws the pixels (or the PDF / SVG / EPS bytes) `rotviz render` writes, `animate`
writes what `rotviz animate` writes (or yields its frames), `compare` reports what `rotviz diff
--json` reports. Bad input raises rotviz.UsageError (a ValueError) and a failing environment (an output
that cannot be written, ffmpeg missing) rotviz.EnvironmentError (an OSError), each with the CLI's
one-line message. One GL context serves the whole process; the GIL is released while drawing.
"""

import os
from pathlib import Path

import numpy as np

from . import _rotviz
from ._rotviz import EnvironmentError, UsageError  # noqa: A004 (rotviz.EnvironmentError is an OSError)

__version__ = _rotviz.__version__
__all__ = ["analyze", "compose", "Analysis", "render", "animate", "compare", "load_png", "Figure", "VectorFigure", "UsageError",
           "EnvironmentError"]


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


def _rotvec(rad, deg):
    """rotvec (radians, as scipy's) or rotvec_deg, as the CLI's --rotvec (each component with its unit)."""
    if rad is not None and deg is not None:
        raise UsageError("rotvec and rotvec_deg both give the rotation vector; give only one")
    if rad is None and deg is None:
        return None
    value, unit = (rad, "rad") if rad is not None else (deg, "deg")
    if isinstance(value, str):
        return value
    flat = np.asarray(value, dtype=float).ravel()
    name = "rotvec" if unit == "rad" else "rotvec_deg"
    if flat.size != 3:
        raise UsageError(f"{name}: expected 3 numbers, got {flat.size}")
    return ",".join(f"{float(v)!r}{unit}" for v in flat)


def _rotation_forms(matrix=None, axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None,
                    euler=None, rotvec=None, rotvec_deg=None):
    forms = {
        "matrix": None if matrix is None else _numbers(matrix, "matrix", 9),
        "axis": None if axis is None else _numbers(axis, "axis", 3),
        "angle": _angle(angle_deg, angle_rad, "angle"),
        "quaternion": None if quaternion is None else _numbers(quaternion, "quaternion", 4),
        "gibbs": None if gibbs is None else _numbers(gibbs, "gibbs", 3),
        "euler": _euler(euler),
        "rotvec": _rotvec(rotvec, rotvec_deg),
    }
    return {k: v for k, v in forms.items() if v is not None}


_VECTORS = ("axis", "gibbs", "c2", "c3", "v0", "v1", "d_plus", "d_minus", "v0_proj", "v1_proj",
            "gibbs_by_rule", "gibbs_from_matrix", "singular_values")
_MATRICES = ("matrix", "cayley_matrix", "cayley_matrix_eq1", "nearest_rotation_of", "of")


def _to_numpy(key, value):
    """The JSON's lists as numpy arrays: 3-vectors, 3×3 matrices, the quaternion as [w, x, y, z],
    the eigenvalues as a complex array; None stays None (a null in the JSON)."""
    if value is None or key == "checks":  # checks: residuals by name (one is named "quaternion")
        return value
    if key in _VECTORS or key in _MATRICES:
        return np.array([np.nan if x is None else x for x in np.ravel(np.array(value, dtype=object))],
                        dtype=float).reshape(np.shape(value))
    if key == "quaternion":
        return np.array([value[k] for k in ("w", "x", "y", "z")], dtype=float)
    if key == "eigenvalues":
        return np.array([complex(e["re"], e["im"]) for e in value])
    if isinstance(value, dict):
        return {k: _to_numpy(k, v) for k, v in value.items()}
    if isinstance(value, list) and value and isinstance(value[0], dict):
        return [{k: _to_numpy(k, v) for k, v in e.items()} for e in value]
    return value


class Analysis:
    """What `rotviz analyze --json` prints, with numpy arrays: `matrix` (3, 3), `axis`, `gibbs`,
    `c2`, `c3` (3,), `quaternion` (4,) in the order (w, x, y, z) with w ≥ 0, `eigenvalues` (3,)
    complex, `rotvec` (3,) in radians (φω, as scipy's as_rotvec) and `rotvec_deg`; every other
    key of the JSON as an attribute too (`angle_rad`, `gibbs_relative_accuracy`, `point`,
    `composition`, …), None where the JSON has null. a["key"] reads the same values;
    to_dict() is the JSON object itself, json() its text."""

    def __init__(self, obj):
        self._obj = obj
        self._values = {k: _to_numpy(k, v) for k, v in obj.items()}
        rad, axis = obj.get("angle_rad"), self._values.get("axis")
        if rad is None:
            self._values["rotvec"] = None
        else:
            self._values["rotvec"] = np.zeros(3) if axis is None else rad * axis
        self._values["rotvec_deg"] = None if rad is None else np.degrees(self._values["rotvec"])

    def __getattr__(self, name):
        try:
            return self.__dict__["_values"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __getitem__(self, key):
        return self._values[key]

    def __contains__(self, key):
        return key in self._values

    def keys(self):
        return self._values.keys()

    def to_dict(self):
        """The object of `rotviz analyze --json` (nested lists and dicts), a deep copy."""
        import copy

        return copy.deepcopy(self._obj)

    def json(self, **kwargs):
        """The JSON text of to_dict() (json.dumps keywords, e.g. indent=2)."""
        import json

        return json.dumps(self._obj, **kwargs)

    def __repr__(self):
        return f"rotviz.Analysis(classification={self._obj.get('classification')!r}, angle_deg={self._obj.get('angle_deg')!r})"


def analyze(matrix=None, axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None, euler=None,
            point=None, rotvec=None, tolerance=None, nearest_rotation=False, rotvec_deg=None, factors=None):
    """Every quantity of the notes for one rotation, or a product of rotations: the object
    `rotviz analyze --json` prints, as an Analysis (numpy arrays; .to_dict() for the JSON's dict).

    Give at most one form of the rotation (none: the reference rotation and point): `matrix` (3×3
    or 9 numbers, row-major), `axis` with `angle_deg` or `angle_rad`, `quaternion` (w, x, y, z),
    `gibbs`, `euler` ("ZYX:30,20,10" or ("ZYX", [30, 20, 10]) in degrees), `rotvec` (radians, as
    scipy's) or `rotvec_deg`. Or `factors`, a list of such forms as dicts in the order they act
    (first factors[0]: A = Aₙ ⋯ A₁, the CLI's FORM --then FORM …). `point` adds the rhombus;
    `tolerance` and `nearest_rotation` as in the CLI.
    """
    forms = _rotation_forms(matrix, axis, angle_deg, angle_rad, quaternion, gibbs, euler, rotvec, rotvec_deg)
    options = {}
    if point is not None:
        options["point"] = _numbers(point, "point", 3)
    if tolerance is not None:
        options["tolerance"] = repr(float(tolerance))
    if factors is None:
        return Analysis(_rotviz.analyze({**forms, **options}, bool(nearest_rotation)))
    if forms:
        raise UsageError("factors and a rotation form both give the rotation; give only one")
    factors = list(factors)
    if not factors:
        raise UsageError("factors: expected at least one rotation")
    try:
        forms = [_rotation_forms(**f) for f in factors]
    except TypeError as e:
        raise UsageError(f"factors: {e}") from None
    words = [[f"--{k}={v}" for k, v in f.items()] for f in forms[1:]]
    return Analysis(_rotviz.analyze_product({**forms[0], **options}, words, bool(nearest_rotation)))


def compose(*factors, point=None, tolerance=None, nearest_rotation=False):
    """The product of rotations given in the order they act, each a dict of one form
    (dict(axis=[0, 0, 1], angle_deg=90), dict(gibbs=[1, 0, 0]), …): analyze(factors=factors).
    compose(A₁, A₂) is A = A₂A₁ with its factors, the composition rule and its accuracy."""
    return analyze(factors=factors, point=point, tolerance=tolerance, nearest_rotation=nearest_rotation)


class Figure(np.ndarray):
    """A rendered figure: a (height, width, 3) or (height, width, 4) uint8 numpy array that also
    keeps the scene text and flags it was drawn from. A notebook displays it inline (_repr_png_);
    save() writes the PNG `rotviz render` writes. Slices and arithmetic give plain arrays."""

    scene_text = ""
    flags = ""
    alt_text = ""  #: the figure described in words (the PNG's Description)

    def __array_finalize__(self, obj):
        self.scene_text = getattr(obj, "scene_text", "")
        self.flags = getattr(obj, "flags", "")
        self.alt_text = getattr(obj, "alt_text", "")

    def __array_wrap__(self, out, context=None, *args):
        return np.asarray(out)  # a computed array is no longer the figure

    def __getitem__(self, key):
        return np.asarray(self)[key]

    def png(self):
        """The PNG bytes `rotviz render` writes: the text chunks that describe the figure (alt text)
        and let `rotviz scene` remake it."""
        return _rotviz.encode_png(np.asarray(self), self.scene_text, self.flags, self.alt_text)

    def _repr_png_(self):
        return self.png()

    def save(self, path):
        """Writes the PNG to `path` (a temporary file renamed into place, as the CLI does)."""
        _write_atomically(Path(path), self.png())


class VectorFigure(bytes):
    """A figure as the bytes of a PDF, SVG or EPS file (render(format=...)): exactly what
    `rotviz render -o fig.pdf` writes. `alt_text` describes the figure in words (the SVG's
    <desc>, the PDF's Subject); save() writes the file. A notebook shows an SVG inline."""

    format = ""
    alt_text = ""

    def save(self, path):
        """Writes the file to `path` (a temporary file renamed into place)."""
        _write_atomically(Path(path), bytes(self))

    def _repr_svg_(self):
        return self.decode("utf-8") if self.format == "svg" else None


def _write_atomically(path, data):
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
    flags = {k: v for k, v in flags.items() if v is not None and v is not False}
    rotation = {k: flags.pop(k) for k in ("matrix", "axis", "angle_deg", "angle_rad", "quaternion", "gibbs",
                                          "euler", "rotvec", "rotvec_deg") if k in flags}
    args = [f"--{k}={v}" for k, v in _rotation_forms(**rotation).items()]
    for key, value in flags.items():
        name = "--" + key.replace("_", "-")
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


def render(scene=None, *, width=None, height=None, supersample=None, theme=None, transparent=False,
           colorblind=False, azimuth=None, elevation=None, projection=None, body=None, no_overlay=False,
           no_labels=False, label_font=None, vector_decoration=None, point=None, allow_path=None, matrix=None,
           axis=None, angle_deg=None, angle_rad=None, quaternion=None, gibbs=None, euler=None, rotvec=None,
           rotvec_deg=None, nearest_rotation=False, gl=None, format="png"):
    """Draws a figure, as `rotviz render` draws it.

    scene: None (the built-in default figure), a path to a scene file, or TOML text.
    width, height: output pixels (1..8192; default 1280 × 720 or the scene's).
    supersample: render N× larger and downsample, 1..4 (print quality).
    theme: "light" (print) or "dark" (slides).
    transparent: a transparent background (an RGBA figure).
    colorblind: the colour-blind-safe palette (Okabe–Ito).
    azimuth, elevation: the camera, in degrees (azimuth from +x towards +y, elevation above xy).
    projection: "orthographic" or "perspective".
    body: "standard" or "reference_box".
    no_overlay, no_labels: leave out the analysis panel, the labels.
    label_font: the labels' font, a fontconfig family or a font file (default STIXGeneral).
    vector_decoration: how vector labels are marked: "plain", "arrow" or "bold".
    point: v₀, three numbers. allow_path: folders a scene's mesh may be read from.
    matrix, axis with angle_deg or angle_rad, quaternion, gibbs, euler, rotvec (radians) or
    rotvec_deg: the rotation, as in analyze(); nearest_rotation projects a non-orthogonal matrix
    onto the rotations.
    gl: the GL context, "auto" (EGL, else OSMesa), "egl" or "osmesa"; the process's first figure
    chooses it (one context per process).
    format: "png" returns a Figure (a numpy uint8 array, H × W × 3, or × 4 when transparent);
    "pdf", "svg" or "eps" return a VectorFigure (the file's bytes). Both carry alt_text.

    Bad input raises UsageError with the CLI's message.
    """
    flags = dict(width=None if width is None else int(width), height=None if height is None else int(height),
                 supersample=supersample, theme=theme, transparent=transparent, colorblind=colorblind,
                 azimuth=azimuth, elevation=elevation, projection=projection, body=body, no_overlay=no_overlay,
                 no_labels=no_labels, label_font=label_font, vector_decoration=vector_decoration, point=point,
                 allow_path=allow_path, matrix=matrix, axis=axis, angle_deg=angle_deg, angle_rad=angle_rad,
                 quaternion=quaternion, gibbs=gibbs, euler=euler, rotvec=rotvec, rotvec_deg=rotvec_deg,
                 nearest_rotation=nearest_rotation, gl=gl)
    kind, value = _scene_source(scene)
    if format != "png":
        data, alt_text = _rotviz.render_vector(kind, value, _flag_args(flags), str(format))
        figure = VectorFigure(data)
        figure.format, figure.alt_text = str(format), alt_text
        return figure
    pixels, scene_text, recorded, alt_text = _rotviz.render(kind, value, _flag_args(flags))
    figure = pixels.view(Figure)
    figure.scene_text, figure.flags, figure.alt_text = scene_text, recorded, alt_text
    return figure


def animate(scene=None, output=None, *, frames_count=None, fps=None, path=None, easing=None, frames=None,
            shard=None, shard_layout=None, resume=False, video=None, format=None, quiet=True, **figure):
    """Runs `rotviz animate`: the frames (and manifest.json) exactly as the CLI writes them.

    scene: None (the built-in default) or a path to a scene file.
    output: the folder for the frames (created when missing); returns the manifest (a dict).
      Without it, animate() yields the frames instead, one numpy array each, in order (they are
      drawn into a temporary folder, which is removed afterwards).
    frames_count: N frames (1..100000); fps: frames per second of the video.
    path: "geodesic" or "cayley"; easing: "linear" or "ease-in-out".
    frames: a (first, end) slice of the frames, or "A:B"; shard: "K/N"; shard_layout:
      "interleaved" or "contiguous"; resume: keep the complete frames of an earlier run.
    video: also make a video ("clip.mp4", ".gif", or a multi-page ".pdf").
    format: the frames' format, "png" (default), "pdf" or "svg" (with output only).
    quiet: False prints the CLI's progress on stderr.
    **figure: the figure keywords of render() (width, height, theme, axis, angle_deg, …).

    Ctrl-C stops after the current frame, keeps the complete frames (as SIGINT does in the CLI)
    and raises KeyboardInterrupt.
    """
    flags = dict(frames_count=frames_count, fps=fps, path=path, easing=easing, frames=frames, shard=shard,
                 shard_layout=shard_layout, resume=resume, video=video, format=format, **figure)
    if output is None:
        if format not in (None, "png"):
            raise UsageError("format: frames are yielded as arrays (png); give output= for pdf or svg frames")
        return _frames(scene, flags, quiet)
    return _animate(scene, output, flags, quiet)


def _animate(scene, output, flags, quiet):
    import json

    if flags.get("frames") is not None and not isinstance(flags["frames"], str):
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


def _frames(scene, flags, quiet):
    """animate() without output: the frames as arrays (H × W × 3, or × 4 when transparent)."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="rotviz-frames-") as folder:
        manifest = _animate(scene, folder, flags, quiet)
        rgba = bool(flags.get("transparent"))
        for entry in manifest.get("frames", []):
            file = Path(folder) / entry["file"]
            pixels = load_png(file)
            file.unlink()  # one frame on disk and in memory at a time once yielded
            yield pixels if rgba else np.ascontiguousarray(pixels[:, :, :3])


def compare(expected, actual, *, max_delta=0, max_pixels=0, max_rms=None):
    """Compares two images as `rotviz diff EXPECTED ACTUAL --json` does and returns its object:
    identical, within_tolerance, max_delta (the largest seen), pixels_over, share (a fraction),
    rms, width, height.

    expected, actual: PNG paths or arrays (H × W × 3 or × 4, uint8; a Figure).
    max_delta: levels (0..255) a channel may differ by without the pixel counting.
    max_pixels: the percentage (0..100, or a string such as "0.5%") of pixels that may count.
    max_rms: also require the RMS difference (0..255 scale) to be at most this.
    """
    def pixels(image):
        if isinstance(image, (str, os.PathLike)):
            return load_png(image)
        return np.asarray(image)

    return _rotviz.compare(pixels(expected), pixels(actual), str(max_delta), str(max_pixels),
                           None if max_rms is None else str(max_rms))


def load_png(path):
    """A PNG file as an (H, W, 4) uint8 array (straight RGBA; alpha 255 where opaque)."""
    return _rotviz.load_png(os.fspath(path))
