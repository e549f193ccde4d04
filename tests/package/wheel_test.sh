#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Python wheel as a notebook user installs it: built from python/ with Debian's python3-build,
# -setuptools and -wheel (python3 -m build --wheel --no-isolation, taking the build under test's
# extension), pip-installed into a fresh venv of the same python3 (numpy from Debian through
# --system-site-packages, nothing from the network), imported and drawn with from outside the tree.
#   wheel_test.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) python=$3
fail() { echo "wheel_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# A copy of what the wheel is built from, so that the build's leftovers stay out of the repository.
mkdir -p "$tmp/src" && cp "$src/CMakeLists.txt" "$tmp/src/" && cp -r "$src/python" "$tmp/src/python"
(cd "$tmp" && ROTVIZ_CMAKE_BUILD_DIR=$build "$python" -m build --wheel --no-isolation --outdir "$tmp/dist" "$tmp/src/python") \
  >"$tmp/build.log" 2>&1 || { tail -40 "$tmp/build.log" >&2; fail "python3 -m build --wheel failed"; }
wheel=$(ls "$tmp"/dist/rotviz-*.whl) || fail "no wheel in $tmp/dist"
tag=$("$python" -c 'import sys; print(f"cp{sys.version_info.major}{sys.version_info.minor}")')
[[ $(basename "$wheel") == rotviz-*-$tag-$tag-linux_*.whl ]] || fail "the wheel's tags are not this Python's: $(basename "$wheel")"
listing=$("$python" -m zipfile -l "$wheel")
for f in rotviz/__init__.py rotviz/__init__.pyi rotviz/py.typed "rotviz/_rotviz.cpython-"; do
  grep -qF "$f" <<<"$listing" || fail "the wheel lacks $f: $listing"
done

"$python" -m venv --system-site-packages "$tmp/venv" || fail "python3 -m venv failed"
"$tmp/venv/bin/python" -m pip install --no-index --no-build-isolation -q "$wheel" >"$tmp/pip.log" 2>&1 \
  || { cat "$tmp/pip.log" >&2; fail "pip install of the wheel failed"; }
cd "$tmp"
"$tmp/venv/bin/python" - "$tmp/venv" <<'PY' || fail "the installed wheel does not work"
import inspect, io, pydoc, sys
import rotviz
assert rotviz.__file__.startswith(sys.argv[1] + "/"), rotviz.__file__
a = rotviz.analyze(axis=[0, 0, 1], angle_deg=90)
assert abs(a["angle_deg"] - 90) < 1e-9
f = rotviz.render(width=96, height=54)
assert f.shape == (54, 96, 3) and f.any() and f.alt_text
svg = rotviz.render(width=96, height=54, no_overlay=True, format="svg")
assert svg.startswith(b"<?xml") or b"<svg" in svg[:200]
text = pydoc.render_doc(rotviz.render, renderer=pydoc.plaintext)
missing = [p for p in inspect.signature(rotviz.render).parameters if p not in text]
assert not missing, missing
print("ok", f.shape, len(svg))
PY
echo "wheel_test: $(basename "$wheel") installs into a venv of $python and draws"
