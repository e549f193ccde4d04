# SPDX-License-Identifier: MIT
"""The Python module against the command line it wraps: rotviz.analyze gives the object of
`rotviz analyze --json`, rotviz.render the pixels of `rotviz render`, rotviz.animate the frames of
`rotviz animate`, and bad input the CLI's one-line message as an exception."""

import json
import os
import re
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

import rotviz

BINARY = os.environ["ROTVIZ_BINARY"]
SCENES = Path(os.environ["ROTVIZ_SCENES_DIR"])


def cli(*args, **kwargs):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, **kwargs)


def cli_json(*args):
    r = cli("analyze", "--json", *args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cli_error(*args):
    r = cli(*args)
    assert r.returncode == 2
    line = r.stderr.decode().strip()
    assert line.startswith("rotviz: error: ")
    return line[len("rotviz: error: "):]


def test_analyze_matches_the_cli_json():
    assert rotviz.analyze(axis=[0, 0, 1], angle_deg=90).to_dict() == cli_json("--axis", "0,0,1", "--angle", "90")
    got = rotviz.analyze(axis=(0.3, 0.5, 0.81), angle_rad=1.2, point=np.array([1.0, 0.6, 0.3])).to_dict()
    assert got == cli_json("--axis", "0.3,0.5,0.81", "--angle", "1.2rad", "--point", "1,0.6,0.3")
    assert list(got) == list(cli_json("--axis", "0.3,0.5,0.81", "--angle", "1.2rad", "--point", "1,0.6,0.3"))
    assert rotviz.analyze().to_dict() == cli_json()  # the reference rotation and point
    assert json.loads(rotviz.analyze().json()) == cli_json()


def test_analyze_gives_numpy_arrays():
    a = rotviz.analyze(axis=[0, 0, 2], angle_deg=90, point=[1, 0, 0])
    assert isinstance(a, rotviz.Analysis)
    assert a.matrix.shape == (3, 3) and a.matrix.dtype == float
    assert np.array_equal(a.matrix, [[0, -1, 0], [1, 0, 0], [0, 0, 1]])  # 90° is exact
    assert a.axis.shape == (3,) and np.array_equal(a.axis, [0, 0, 1])
    assert a.quaternion.shape == (4,)  # (w, x, y, z)
    assert a.quaternion == pytest.approx([np.sqrt(0.5), 0, 0, np.sqrt(0.5)], abs=1e-16)
    assert a.eigenvalues.dtype == complex and a.eigenvalues[1] == pytest.approx(1j, abs=1e-15)
    assert a.point["v1"] == pytest.approx([0, 1, 0], abs=1e-16)
    assert a["angle_deg"] == a.angle_deg == 90.0
    # rotvec is radians, as scipy's Rotation.as_rotvec(); rotvec_deg says degrees.
    assert a.rotvec == pytest.approx([0, 0, np.pi / 2], abs=1e-16)
    assert a.rotvec_deg == pytest.approx([0, 0, 90], abs=1e-13)
    assert rotviz.analyze(rotvec=[0, 0, np.pi / 2]).angle_deg == pytest.approx(90)
    assert rotviz.analyze(rotvec_deg=[0, 0, 90]).angle_deg == pytest.approx(90)
    assert rotviz.analyze(rotvec=[0, 0, 1.0]).angle_rad == pytest.approx(1.0, abs=1e-15)


def test_compose_is_the_product_against_exact_fractions():
    from fractions import Fraction

    # --gibbs 1,0,0 --then --gibbs 0.99999999999999,0,0: 1 − b₁·b₂ = 1e-14, the rule exact.
    b2 = 0.99999999999999
    product = rotviz.compose(dict(gibbs=[1, 0, 0]), dict(gibbs=[b2, 0, 0]))
    exact = (1 + Fraction(b2)) / (1 - Fraction(b2))
    rule = product.composition["gibbs_by_rule"]
    assert abs(Fraction(rule[0]) - exact) / exact <= Fraction(product.composition["relative_accuracy"])
    assert product.composition["trusted"] == "rule"
    assert abs(Fraction(product.gibbs[0]) - exact) / exact < Fraction(1, 10**15)
    # 90° about x three times: A₂A₁ is a half turn on the way, the product −90° about x.
    three = rotviz.analyze(factors=[dict(axis=[1, 0, 0], angle_deg=90)] * 3)
    assert three.composition["half_turn_steps"] == [2]
    assert np.array_equal(three.gibbs, [-1, 0, 0])
    assert three.to_dict()["composition"] == cli_json("--axis", "1,0,0", "--angle", "90", "--then", "--axis", "1,0,0",
                                                      "--angle", "90", "--then", "--axis", "1,0,0", "--angle",
                                                      "90")["composition"]
    with pytest.raises(rotviz.UsageError, match="factors and a rotation form"):
        rotviz.analyze(axis=[0, 0, 1], angle_deg=3, factors=[dict(gibbs=[0, 0, 1])])


def test_analyze_takes_every_form():
    quarter = rotviz.analyze(matrix=[[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    assert quarter["angle_deg"] == pytest.approx(90)
    assert quarter["axis"] == pytest.approx([0, 0, 1])
    assert quarter.axis == pytest.approx([0, 0, 1])
    for other in (rotviz.analyze(quaternion=[np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]),
                  rotviz.analyze(gibbs=[0, 0, 1]),
                  rotviz.analyze(euler=("ZYX", [90, 0, 0])),
                  rotviz.analyze(euler="ZYX:90,0,0"),
                  rotviz.analyze(rotvec_deg=[0, 0, 90]),
                  rotviz.analyze(rotvec=[0, 0, np.pi / 2])):
        assert np.allclose(other["matrix"], quarter["matrix"], atol=1e-12)
    half = rotviz.analyze(axis=[1, 1, 0], angle_deg=180)
    assert half["gibbs"] is None and half["axis_sign_ambiguous"] is True
    reflection = rotviz.analyze(matrix=np.diag([1.0, 1.0, -1.0]))
    assert reflection["classification"] == "reflection" and reflection["angle_rad"] is None


def test_analyze_errors_carry_the_cli_message():
    with pytest.raises(rotviz.UsageError) as e:
        rotviz.analyze(axis=[0, 0, 0], angle_deg=30)
    assert str(e.value) == cli_error("analyze", "--axis", "0,0,0", "--angle", "30")
    with pytest.raises(ValueError, match="--axis: needs --angle"):
        rotviz.analyze(axis=[0, 0, 1])
    with pytest.raises(rotviz.UsageError, match="both give the rotation"):
        rotviz.analyze(axis=[0, 0, 1], angle_deg=3, gibbs=[0, 0, 1])
    with pytest.raises(rotviz.UsageError, match="matrix: expected 9 numbers, got 4"):
        rotviz.analyze(matrix=[1, 0, 0, 1])


def test_render_gives_the_pixels_of_the_cli(tmp_path):
    scene = SCENES / "cayley_rhombus.toml"
    cli("render", scene, "-o", tmp_path / "cli.png", "--width", 320, "--height", 180, "--theme", "dark",
        "--azimuth", 30, check=True)
    fig = rotviz.render(scene, width=320, height=180, theme="dark", azimuth=30)
    assert isinstance(fig, np.ndarray) and isinstance(fig, rotviz.Figure)
    assert fig.shape == (180, 320, 3) and fig.dtype == np.uint8
    expected = rotviz.load_png(tmp_path / "cli.png")
    assert np.array_equal(np.asarray(fig), expected[:, :, :3])
    assert np.all(expected[:, :, 3] == 255)
    # The same scene as TOML text, and given by a str path.
    assert np.array_equal(rotviz.render(scene.read_text(), width=320, height=180, theme="dark", azimuth=30), fig)
    assert np.array_equal(rotviz.render(str(scene), width=320, height=180, theme="dark", azimuth=30), fig)


def test_render_flags_and_the_default_figure(tmp_path):
    cli("render", "-o", tmp_path / "d.png", "--width", 200, "--height", 120, "--transparent", "--no-overlay",
        "--axis", "0,0,1", "--angle", "60", check=True)
    fig = rotviz.render(width=200, height=120, transparent=True, no_overlay=True, axis=[0, 0, 1], angle_deg=60)
    assert fig.shape == (120, 200, 4)
    assert np.array_equal(np.asarray(fig), rotviz.load_png(tmp_path / "d.png"))
    assert fig[0, 0, 3] == 0  # the transparent background


def test_repr_png_and_save_remake_the_figure(tmp_path):
    fig = rotviz.render(SCENES / "rodrigues.toml", width=240, height=160, colorblind=True)
    png = fig._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    fig.save(tmp_path / "fig.png")
    assert (tmp_path / "fig.png").read_bytes() == png
    assert np.array_equal(rotviz.load_png(tmp_path / "fig.png")[:, :, :3], fig)
    # `rotviz scene` reads what the module recorded, and the CLI remakes the same pixels from it.
    scene = cli("scene", tmp_path / "fig.png", check=True).stdout
    cli("render", "-", "-o", tmp_path / "again.png", input=scene, check=True)
    assert np.array_equal(rotviz.load_png(tmp_path / "again.png"), rotviz.load_png(tmp_path / "fig.png"))
    # A slice or a computed array is a plain array (it no longer is the figure).
    assert type(fig[10:20]) is np.ndarray and type(fig + 1) is np.ndarray


def test_render_errors_carry_the_cli_message(tmp_path):
    with pytest.raises(rotviz.UsageError) as e:
        rotviz.render(width=0)
    assert str(e.value) == cli_error("render", "--width", "0", "-o", tmp_path / "x.png")
    with pytest.raises(TypeError, match="widht"):  # explicit keywords: a misspelt one is Python's error
        rotviz.render(widht=100)
    with pytest.raises(rotviz.UsageError, match=r"<string>:2: unknown key \"azimut\" in \[camera\]"):
        rotviz.render("[camera]\nazimut = 3\n")
    with pytest.raises(rotviz.UsageError, match="cannot open the scene file"):
        rotviz.render(tmp_path / "missing.toml")
    assert not list(tmp_path.iterdir())


def test_a_failing_label_font_is_a_rotviz_error_and_poisons_nothing():
    # It was a bare RuntimeError, and the next render() aborted the interpreter in ImGui (exit 134).
    with pytest.raises(rotviz.EnvironmentError, match='label font "nosuch"'):
        rotviz.render(width=160, height=90, label_font="nosuch")
    with pytest.raises(rotviz.EnvironmentError, match="label font"):
        rotviz.render(width=160, height=90, label_font="/nonexistent/x.otf")
    assert rotviz.render(width=160, height=90) is not None
    assert rotviz.render(width=160, height=90, label_font="STIXVariants") is not None


def test_threads_share_the_one_context():
    expected = [rotviz.render(width=160, height=90, azimuth=a) for a in (0, 90)]
    results = {}

    def draw(a, i):
        results[i] = rotviz.render(width=160, height=90, azimuth=a)

    threads = [threading.Thread(target=draw, args=(a, i)) for i, a in enumerate((0, 90, 0, 90))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(4):
        assert np.array_equal(results[i], expected[i % 2])


def test_animate_writes_the_frames_of_the_cli(tmp_path):
    scene = SCENES / "spherical_displacement.toml"
    cli("animate", scene, "-o", tmp_path / "cli", "--frames-count", 3, "--width", 160, "--height", 90, "-q", check=True)
    manifest = rotviz.animate(scene, output=tmp_path / "py", frames_count=3, width=160, height=90)
    assert manifest["complete"] is True and len(manifest["frames"]) == 3
    for k in range(3):
        name = f"frame_{k:04d}.png"
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    part = rotviz.animate(scene, output=tmp_path / "part", frames_count=3, frames=(1, None), width=160, height=90)
    assert [f["index"] for f in part["frames"]] == [1, 2]
    with pytest.raises(rotviz.UsageError, match="--frames-count: must be in 1.."):
        rotviz.animate(scene, output=tmp_path / "bad", frames_count=0)
    with pytest.raises(rotviz.UsageError, match="format: frames are yielded as arrays"):
        rotviz.animate(scene, format="svg")


def test_animate_without_output_yields_the_frames_of_the_cli(tmp_path):
    scene = SCENES / "spherical_displacement.toml"
    cli("animate", scene, "-o", tmp_path / "cli", "--frames-count", 3, "--width", 160, "--height", 90, "-q", check=True)
    frames = rotviz.animate(scene, frames_count=3, width=160, height=90)
    assert not isinstance(frames, dict) and iter(frames) is frames  # a generator: nothing drawn yet
    got = list(frames)
    assert len(got) == 3
    for k, frame in enumerate(got):
        assert frame.shape == (90, 160, 3) and frame.dtype == np.uint8
        assert np.array_equal(frame, rotviz.load_png(tmp_path / "cli" / f"frame_{k:04d}.png")[:, :, :3])
    assert not np.array_equal(got[0], got[2])  # the body turns


@pytest.mark.parametrize("fmt", ["svg", "pdf"])
def test_render_vector_formats_are_the_bytes_of_the_cli(tmp_path, fmt):
    scene = SCENES / "cayley_rhombus.toml"
    cli("render", scene, "-o", tmp_path / f"cli.{fmt}", "--width", 320, "--height", 180, "--alt-text", "-q", check=True)
    fig = rotviz.render(scene, width=320, height=180, format=fmt)
    assert isinstance(fig, bytes) and isinstance(fig, rotviz.VectorFigure)
    expected = (tmp_path / f"cli.{fmt}").read_bytes()
    # The files differ only in the flags they record (the CLI's include -o and the scene path).
    if fmt == "svg":
        def unflagged(svg):
            return re.sub(rb' flags="[^"]*"', b"", svg)
        assert unflagged(fig) == unflagged(expected) and unflagged(fig) != fig
        assert "<svg" in fig._repr_svg_()
    else:
        (tmp_path / "py.pdf").write_bytes(fig)
        def text(pdf):
            return subprocess.run(["pdftotext", pdf, "-"], capture_output=True, check=True).stdout
        assert fig[:5] == b"%PDF-" and text(tmp_path / "py.pdf") == text(tmp_path / "cli.pdf")
        assert b"v" in text(tmp_path / "py.pdf")  # the labels are text in the PDF
    alt = cli("render", scene, "-o", tmp_path / "alt.png", "--width", 320, "--height", 180, "--alt-text", "-q",
              check=True).stdout.decode().strip()
    assert fig.alt_text and fig.alt_text == alt
    assert rotviz.render(scene, width=320, height=180).alt_text == alt
    fig.save(tmp_path / f"py.{fmt}")
    assert (tmp_path / f"py.{fmt}").read_bytes() == bytes(fig)
    with pytest.raises(rotviz.UsageError, match="--format"):
        rotviz.render(format="gif")


def test_compare_reports_what_rotviz_diff_reports(tmp_path):
    a = rotviz.render(width=160, height=90)
    b = rotviz.render(width=160, height=90, azimuth=35)
    a.save(tmp_path / "a.png")
    b.save(tmp_path / "b.png")
    for args, kwargs in ((["--max-delta", "6", "--max-pixels", "0.5%"], dict(max_delta=6, max_pixels="0.5%")),
                         (["--max-rms", "2"], dict(max_rms=2)), ([], {})):
        r = cli("diff", tmp_path / "a.png", tmp_path / "b.png", "--json", *args)
        assert r.returncode == 1, r.stderr
        expected = json.loads(r.stdout)
        assert rotviz.compare(tmp_path / "a.png", tmp_path / "b.png", **kwargs) == expected
        assert rotviz.compare(a, b, **kwargs) == expected  # arrays: the same numbers
    same = rotviz.compare(a, tmp_path / "a.png")
    assert same["identical"] is True and same["within_tolerance"] is True and same["rms"] == 0
    with pytest.raises(rotviz.UsageError, match="--max-delta must be an integer"):
        rotviz.compare(a, b, max_delta=300)
    with pytest.raises(rotviz.UsageError, match="size"):
        rotviz.compare(a, rotviz.render(width=80, height=90))


def test_render_has_a_keyword_for_every_figure_flag_of_the_cli():
    import inspect

    help_text = cli("render", "--help", check=True).stdout.decode()
    flags = set(re.findall(r"^\s+(?:-\w, )?--([a-z][a-z-]*)", help_text, re.M))
    # Not figure flags: where and how the file is written; --angle is angle_deg / angle_rad.
    flags -= {"help", "version", "output", "format", "latex", "times", "layout", "alt-text", "quiet", "angle"}
    params = inspect.signature(rotviz.render).parameters
    names = {f.replace("-", "_") for f in flags}
    assert names and names <= set(params), names - set(params)
    assert {"angle_deg", "angle_rad", "format"} <= set(params)
    assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for n, p in params.items() if n != "scene")
    doc = rotviz.render.__doc__
    assert all(name in doc for name in params), [name for name in params if name not in doc]
