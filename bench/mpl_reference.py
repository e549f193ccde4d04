#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The reference figure drawn with matplotlib's mplot3d (Agg): the peer that bench/*.sh time
rotviz against, side by side, as whole processes.

    /usr/bin/python3 bench/mpl_reference.py --still out.png     # the still (the body at θ = φ)
    /usr/bin/python3 bench/mpl_reference.py --frames DIR        # DIR/frame_000.png … frame_059.png

The figure (the same content as assets/scenes/reference.toml, the built-in default of rotviz):

* 1280 × 720 pixels, RGB, white background; world right-handed with z up.
* Camera: orthographic, elevation 50°, azimuth −140° (looking at the origin from
  (cos 50° cos(−140°), cos 50° sin(−140°), sin 50°)); the cube [−2.2, 2.2]³ fills about the height.
* The rotation: φ = 100° about ω = (0.3, 0.5, 0.81)/|…|, A = I + sin φ K + (1 − cos φ) K²,
  K = [ω]×; the point v₀ = (1.0, 0.6, 0.3), a corner of the body, and v₁ = A v₀.
* The body: a box 2.0 × 1.2 × 0.6 centred at the origin, each face 16 × 16 quads split into two
  triangles (3072 triangles), flat-shaded with s = 0.35 + 0.65 max(0, n·l) towards the light l
  that rotviz turns with its camera (l = (0.8, −0.3, 0.6)/|…| at elevation 15°, azimuth 20°:
  light_for), colour (0.80, 0.76, 0.66); drawn rotated by R(ω, θ).
* Arrows (quiver, line width 2.5): the axis from −2.2ω to 2.2ω (0.15, 0.15, 0.15); v₀
  (0.12, 0.35, 0.85); v₁ (0.85, 0.18, 0.15); d⁺ = v₀ + v₁ (0.10, 0.62, 0.25); d⁻ from v₀ to v₁
  (0.62, 0.20, 0.75).
* The rhombus 0 → v₀ → v₀ + v₁ → v₁ → 0, dashed grey (0.35, 0.35, 0.35).
* The invariant plane D: a disc ⟂ ω of radius 2 (one 64-gon), (0.45, 0.65, 0.95) at α = 0.35.
* The arc φ in D from the projection of v₀ to that of v₁, 49 points, orange (0.95, 0.55, 0.05).
* A panel at the top left, monospace: A to 3 decimals, φ, ω and "θ = …° (frame k/59)", on a
  white box at 85 % opacity.

The still shows the body at θ = φ; the animation has 60 frames k = 0 … 59 at θ_k = φ k/59, where
only the body and the θ line change. matplotlib has no depth buffer across artists, so arrows
inside the body are not hidden as rotviz hides them; the work per frame is what is compared.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

WIDTH, HEIGHT, DPI = 1280, 720, 100
ELEVATION, AZIMUTH = 50.0, -140.0  # assets/scenes/reference.toml's [camera]
HALF_EXTENT = 2.2
AXIS = np.array([0.3, 0.5, 0.81]) / np.linalg.norm([0.3, 0.5, 0.81])
ANGLE = np.radians(100.0)
V0 = np.array([1.0, 0.6, 0.3])


def camera_basis(elevation, azimuth):
    """(to_eye, right, up) of rotviz's camera (rotviz/render/figure/camera.cpp), degrees."""
    e, a = np.radians(elevation), np.radians(azimuth)
    to_eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    right = np.cross([0.0, 0.0, 1.0], to_eye)
    right /= np.linalg.norm(right)
    return to_eye, right, np.cross(to_eye, right)


def light_for(elevation, azimuth):
    """rotviz's light turns with the camera (gl/renderer.cpp light_for): (0.8, −0.3, 0.6) seen
    from elevation 15°, azimuth 20°, carried to this camera."""
    light = np.array([0.8, -0.3, 0.6]) / np.linalg.norm([0.8, -0.3, 0.6])
    e0, r0, u0 = camera_basis(15.0, 20.0)
    e, r, u = camera_basis(elevation, azimuth)
    return (light @ r0) * r + (light @ u0) * u + (light @ e0) * e


LIGHT = light_for(ELEVATION, AZIMUTH)
BODY_RGB = np.array([0.80, 0.76, 0.66])


def rodrigues(axis, angle):
    """R(ω, θ) = I + sin θ K + (1 − cos θ) K², K = [ω]× (|ω| = 1)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


A = rodrigues(AXIS, ANGLE)
V1 = A @ V0


def box_triangles(size=(2.0, 1.2, 0.6), n=16):
    """The body: (triangles (T, 3, 3), normals (T, 3)), 6 faces × n² quads × 2 triangles."""
    half = np.asarray(size) / 2
    grid = np.linspace(-1.0, 1.0, n + 1)
    triangles, normals = [], []
    for axis in range(3):
        u, v = [(1, 2), (2, 0), (0, 1)][axis]
        for sign in (-1.0, 1.0):
            normal = np.zeros(3)
            normal[axis] = sign
            for i in range(n):
                for j in range(n):
                    corners = []
                    for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)):
                        p = np.zeros(3)
                        p[axis], p[u], p[v] = sign * half[axis], grid[a] * half[u], grid[b] * half[v]
                        corners.append(p)
                    triangles += [[corners[0], corners[1], corners[2]], [corners[0], corners[2], corners[3]]]
                    normals += [normal, normal]
    return np.array(triangles), np.array(normals)


def panel(theta, k, n):
    rows = "\n".join("    [" + " ".join(f"{x:7.3f}" for x in row) + " ]" for row in A)
    return (f"A =\n{rows}\nφ = {np.degrees(ANGLE):.1f}°\n"
            f"ω = ({AXIS[0]:.3f}, {AXIS[1]:.3f}, {AXIS[2]:.3f})\n"
            f"θ = {np.degrees(theta):5.1f}°  (frame {k}/{n - 1})")


class ReferenceFigure:
    """Everything static is built once; set_pose() moves the body and rewrites the panel."""

    def __init__(self):
        self.triangles, self.normals = box_triangles()
        self.figure = plt.figure(figsize=(WIDTH / DPI, HEIGHT / DPI), dpi=DPI)
        ax = self.figure.add_axes([0, 0, 1, 1], projection="3d", proj_type="ortho")
        ax.set_xlim(-HALF_EXTENT, HALF_EXTENT)
        ax.set_ylim(-HALF_EXTENT, HALF_EXTENT)
        ax.set_zlim(-HALF_EXTENT, HALF_EXTENT)
        ax.set_box_aspect((1, 1, 1), zoom=1.45)
        ax.view_init(elev=ELEVATION, azim=AZIMUTH)
        ax.set_axis_off()
        self.body = Poly3DCollection(self.triangles, antialiased=True, edgecolor="none", linewidth=0)
        ax.add_collection3d(self.body)

        e1 = np.cross(AXIS, [1.0, 0.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(AXIS, e1)
        t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        disc = 2.0 * (np.outer(np.cos(t), e1) + np.outer(np.sin(t), e2))
        ax.add_collection3d(Poly3DCollection([disc], facecolors=[(0.45, 0.65, 0.95, 0.35)], edgecolors="none"))

        def arrow(start, vector, colour):
            ax.quiver(*start, *vector, color=colour, linewidth=2.5, normalize=False,
                      arrow_length_ratio=0.16 / np.linalg.norm(vector) + 0.04)

        origin = np.zeros(3)
        arrow(-HALF_EXTENT * AXIS, 2 * HALF_EXTENT * AXIS, (0.15, 0.15, 0.15))
        arrow(origin, V0, (0.12, 0.35, 0.85))
        arrow(origin, V1, (0.85, 0.18, 0.15))
        arrow(origin, V0 + V1, (0.10, 0.62, 0.25))
        arrow(V0, V1 - V0, (0.62, 0.20, 0.75))
        rhombus = np.array([origin, V0, V0 + V1, V1, origin])
        ax.plot(*rhombus.T, color=(0.35, 0.35, 0.35), linewidth=1.2, linestyle="--")

        p0 = V0 - (V0 @ AXIS) * AXIS
        radius = np.linalg.norm(p0)
        a0 = p0 / radius
        b0 = np.cross(AXIS, a0)
        s = np.linspace(0, ANGLE, 49)
        arc = radius * (np.outer(np.cos(s), a0) + np.outer(np.sin(s), b0))
        ax.plot(*arc.T, color=(0.95, 0.55, 0.05), linewidth=2.0)
        self.text = ax.text2D(0.015, 0.975, "", transform=self.figure.transFigure, family="monospace",
                              fontsize=13, va="top", ha="left",
                              bbox=dict(boxstyle="square,pad=0.5", facecolor="white", alpha=0.85,
                                        edgecolor=(0.6, 0.6, 0.6)))

    def set_pose(self, theta, k, n):
        r = rodrigues(AXIS, theta)
        shade = 0.35 + 0.65 * np.clip((self.normals @ r.T) @ LIGHT, 0, None)
        colours = np.concatenate([BODY_RGB[None, :] * shade[:, None], np.ones((len(shade), 1))], axis=1)
        self.body.set_verts(self.triangles @ r.T)
        self.body.set_facecolor(colours)
        self.text.set_text(panel(theta, k, n))

    def save(self, path):
        self.figure.savefig(path, dpi=DPI)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--still", metavar="PNG", help="write the still (θ = φ)")
    parser.add_argument("--frames", metavar="DIR", help="write the animation's frames into DIR")
    parser.add_argument("--n", type=int, default=60, help="frames of the animation (60)")
    args = parser.parse_args()
    if not args.still and not args.frames:
        parser.error("give --still PNG and/or --frames DIR")
    if args.n < 2:
        parser.error("--n must be at least 2")
    figure = ReferenceFigure()
    if args.still:
        figure.set_pose(ANGLE, args.n - 1, args.n)
        figure.save(args.still)
    if args.frames:
        os.makedirs(args.frames, exist_ok=True)
        for k in range(args.n):
            figure.set_pose(ANGLE * k / (args.n - 1), k, args.n)
            figure.save(os.path.join(args.frames, f"frame_{k:03d}.png"))


if __name__ == "__main__":
    main()
