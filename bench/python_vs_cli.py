# SPDX-License-Identifier: MIT
"""A figure from a notebook against a figure from the command line, side by side in one run:
rotviz.render + save (one GL context for the whole process) and `rotviz render` (a process each),
interleaved, medians. Run from the repository with the module's python3 after a release build:
    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_vs_cli.py [N] [SCENE]
"""
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import rotviz

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10
scene = sys.argv[2] if len(sys.argv) > 2 else "assets/scenes/reference.toml"
cli = "build/release/app/rotviz"
with tempfile.TemporaryDirectory() as tmp:
    rotviz.render(scene)  # the context and shaders, once a process
    module, process = [], []
    for _ in range(n):
        t = time.perf_counter()
        rotviz.render(scene).save(Path(tmp) / "module.png")
        module.append(time.perf_counter() - t)
        t = time.perf_counter()
        subprocess.run([cli, "render", scene, "-q", "-o", str(Path(tmp) / "cli.png")], check=True)
        process.append(time.perf_counter() - t)
m, p = statistics.median(module), statistics.median(process)
print(f"{scene}, {n} figures: rotviz.render + save {m * 1000:.0f} ms, rotviz render (a process) {p * 1000:.0f} ms: "
      f"{p / m:.2f}x")
