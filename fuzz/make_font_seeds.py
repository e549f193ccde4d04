#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Seeds for fuzz_font: truncated and offset-corrupted TrueType and OpenType files.

    python3 fuzz/make_font_seeds.py OUT_DIR [FONT ...]

Each FONT (default: the installed DejaVu Sans, a TrueType font with glyf/loca, and STIX General
Italic and STIX Size One, OpenType with CFF) is written whole, cut at several lengths, and once
per table with that table's offset or length moved past the end of the file; then with the
offsets inside cmap, loca, hhea and head that a reader trusts made wrong. The fonts are read
from the system at fuzz time (scripts/fuzz.sh, the FuzzCorpus test), never committed.
"""
import os
import struct
import sys

DEFAULT_FONTS = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/opentype/stix/STIXGeneral-Italic.otf",
    "/usr/share/fonts/opentype/stix/STIXSizeOneSym-Regular.otf",
]


def tables(font):
    count = struct.unpack_from(">H", font, 4)[0]
    out = {}
    for i in range(count):
        at = 12 + 16 * i
        if at + 16 > len(font):
            break
        tag = font[at:at + 4].decode("latin-1")
        offset, length = struct.unpack_from(">II", font, at + 8)
        out[tag] = (at, offset, length)
    return out


def patched(font, at, fmt, value):
    b = bytearray(font)
    if at + struct.calcsize(fmt) <= len(b):
        struct.pack_into(fmt, b, at, value)
    return bytes(b)


def _pair(font, at, a, b):
    """`font` with the two big-endian int16 at `at` set to a, b."""
    out = bytearray(font)
    if at + 4 <= len(out):
        struct.pack_into(">hh", out, at, a, b)
    return bytes(out)


def variants(font):
    yield "whole", font
    for cut in (12, 100, len(font) // 3, len(font) // 2, len(font) - 1):
        yield f"cut{cut}", font[:cut]
    t = tables(font)
    for tag, (entry, offset, length) in t.items():
        name = tag.strip().replace("/", "_")
        yield f"{name}_offset_past_end", patched(font, entry + 8, ">I", len(font) + 4096)
        yield f"{name}_length_huge", patched(font, entry + 12, ">I", 0xFFFFFFF0)
        yield f"{name}_offset_last_byte", patched(font, entry + 8, ">I", len(font) - 2)
    if "cmap" in t:
        _, cmap, _ = t["cmap"]
        n = struct.unpack_from(">H", font, cmap + 2)[0]
        for i in range(min(n, 4)):
            yield f"cmap_subtable{i}_past_end", patched(font, cmap + 4 + 8 * i + 4, ">I", len(font))
            yield f"cmap_subtable{i}_format2", patched(font, cmap + struct.unpack_from(">I", font, cmap + 8 + 8 * i)[0], ">H", 2)
        yield "cmap_many_subtables", patched(font, cmap + 2, ">H", 0xFFFF)
    if "loca" in t and "head" in t:
        _, loca, length = t["loca"]
        b = bytearray(font)
        for at in range(loca, min(loca + length, len(b) - 1), 2):
            struct.pack_into(">H", b, at, 0xFFFF)
        yield "loca_past_glyf", bytes(b)
        _, head, _ = t["head"]
        yield "head_loca_format5", patched(font, head + 50, ">h", 5)
        yield "head_loca_format_long", patched(font, head + 50, ">h", 1)
    if "hhea" in t:
        _, hhea, _ = t["hhea"]
        yield "hhea_no_metrics", patched(font, hhea + 34, ">H", 0)
        yield "hhea_many_metrics", patched(font, hhea + 34, ">H", 0xFFFF)
        # A line a few units tall: ImGui sizes a font by its line (ascender − descender), so its
        # glyphs come out thousands of pixels large (fuzz_font found this one: 37 units of 9728,
        # a 1 000 px glyph that ImGui's FreeType builder copied past its 256 KiB buffer).
        yield "hhea_line_37_units", _pair(font, hhea + 4, 20, -17)
        if "OS/2" in t:  # no hhea line: FreeType takes the OS/2 one, 1 unit tall (rotviz's own guess is 1.2 em)
            _, os2, _ = t["OS/2"]
            yield "hhea_zero_os2_line_1_unit", _pair(_pair(_pair(font, hhea + 4, 0, 0), os2 + 68, 1, 0), os2 + 74, 1, 0)
    if "maxp" in t:
        _, maxp, _ = t["maxp"]
        yield "maxp_many_glyphs", patched(font, maxp + 4, ">H", 0xFFFF)
    if "head" in t:
        _, head, _ = t["head"]
        yield "head_zero_units", patched(font, head + 18, ">H", 0)
    yield "tables_0xffff", patched(font, 4, ">H", 0xFFFF)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    fonts = sys.argv[2:] or [f for f in DEFAULT_FONTS if os.path.exists(f)]
    written = 0
    for path in fonts:
        with open(path, "rb") as f:
            font = f.read()
        stem = os.path.splitext(os.path.basename(path))[0]
        for name, data in variants(font):
            with open(os.path.join(out, f"{stem}.{name}"), "wb") as f:
                f.write(data)
            written += 1
    print(f"make_font_seeds.py: {written} seeds from {len(fonts)} fonts in {out}")


if __name__ == "__main__":
    main()
