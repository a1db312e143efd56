#!/usr/bin/python3
"""Draws the surface consistency figure from surface_consistency_test's CSV (standard library only).

Usage: scripts/plot_surface_consistency.py [build/surface_consistency_peeling.csv] [OUT.png]
Panels: the rendered image (red = total alpha, green = the volume's share), the picker's
prediction in the same colours, and |rendered - predicted| of the volume's share (green)
with 1/255 drawn as 32 grey levels (8/255 and more is white).
"""
import csv
import struct
import sys
import zlib


def png(path, width, height, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "build/surface_consistency_peeling.csv"
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/images/surface-consistency.png"
    px = {}
    for r in csv.DictReader(open(src)):
        px[(int(r["i"]), int(r["j"]))] = r
    w = max(i for i, _ in px) + 1
    h = max(j for _, j in px) + 1
    clamp = lambda v: max(0, min(255, int(round(v))))
    scale, gap = 2, 4
    width = 3 * w * scale + 2 * gap
    rows = []
    for y in range(h * scale):
        row = []
        for panel in range(3):
            for x in range(w * scale):
                r = px[(x // scale, y // scale)]
                if panel == 0:
                    row += [clamp(float(r["rendered_r"])), clamp(float(r["rendered_g"])), 0]
                elif panel == 1:
                    row += [clamp(float(r["predicted_r"])), clamp(float(r["predicted_g"])), 0]
                else:
                    d = clamp(32 * abs(float(r["rendered_g"]) - float(r["predicted_g"])))
                    row += [d, d, d]
            if panel < 2:
                row += [255, 255, 255] * gap
        rows.append(row)
    png(out, width, h * scale, rows)
    print(out)


main()
