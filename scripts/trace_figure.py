#!/usr/bin/env python3
"""docs/images/cpr-demo*.png: the demo study traced along the aorta into the left iliac
from a stroke of jittered rays (as a hand would drag in the 3D view, seen from the front and
27 degrees right), then read as straightened and stretched CPR by sightline-cli.
  scripts/trace_figure.py [BUILD_DIR]      (python3 standard library only)
The curve's column is marked with a dashed line; window -160..440 HU."""
import json, math, os, struct, subprocess, sys, tempfile, zlib

build = sys.argv[1] if len(sys.argv) > 1 else "build"
cli = os.path.join(build, "app", "sightline-cli")
work = tempfile.mkdtemp(prefix="sightline-trace-figure-")
series = os.path.join(work, "series")
subprocess.run([cli, "demo", series], check=True, stdout=subprocess.DEVNULL)

# The demo's aorta axis (phantom/anatomy.cpp) and its left iliac.
top, bif, iliac = (15, 15, 400), (15, 15, -90), (75, 30, -200)
def axis(s):
    if s <= top[2] - bif[2]:
        return (15, 15, top[2] - s)
    f = (s - (top[2] - bif[2])) / math.dist(bif, iliac)
    return tuple(bif[i] + f * (iliac[i] - bif[i]) for i in range(3))
view = (-0.5 / math.hypot(0.5, 1), 1 / math.hypot(0.5, 1), 0)
across = (1 / math.hypot(1, 0.5), 0.5 / math.hypot(1, 0.5), 0)
rays = []
for i in range(250):
    p = axis(370 + 230 * i / 249)
    wobble = 0.7 * math.sin(0.21 * i + 0.4) + 0.4 * math.sin(0.57 * i + 1.9)
    rays.append({"origin": [p[k] + wobble * across[k] - 300 * view[k] for k in range(3)], "direction": list(view)})
with open(os.path.join(work, "rays.json"), "w") as f:
    json.dump({"rays": rays}, f)
curve = os.path.join(work, "aorta.mrk.json")
subprocess.run([cli, "trace", series, "--rays", os.path.join(work, "rays.json"), "--preset", "ct-angio", "--mrk", curve],
               check=True)

def read_nrrd(path):
    data = open(path, "rb").read()
    end = data.index(b"\n\n")
    sizes = [l for l in data[:end].decode().splitlines() if l.startswith("sizes:")][0].split()[1:]
    w, h = int(sizes[0]), int(sizes[1])
    return w, h, struct.unpack("<%df" % (w * h), data[end + 2:end + 2 + 4 * w * h])

def write_png(path, w, h, values, lo=-160.0, hi=440.0, scale=3):
    rows = []
    for y in range(h):
        row = []
        for x in range(w):
            v = values[y * w + x]
            g = 0 if math.isnan(v) else max(0, min(255, int((v - lo) / (hi - lo) * 255)))
            if x == w // 2 and y % 8 < 2:
                g = 255 if g < 128 else 0
            row += [g] * scale
        rows += [bytes(row)] * scale
    raw = b"".join(b"\x00" + r for r in rows)
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w * scale, h * scale, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))

for name, extra in [("cpr-demo-straightened", []), ("cpr-demo-stretched-90", ["--mode", "stretched", "--rotation", "90"])]:
    out = os.path.join(work, name + ".nrrd")
    subprocess.run([cli, "cpr", series, "--curve", curve, "--out", out, "--width", "80"] + extra, check=True)
    write_png(os.path.join("docs", "images", name + ".png"), *read_nrrd(out))
subprocess.run(["rm", "-rf", work], check=True)
