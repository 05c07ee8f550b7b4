#!/usr/bin/env python3
"""Renders what OpenCASCADE opens from our STEP file: the triangles and edge polylines
that `quadpart_occt_check --tessellate FILE OUT.txt` writes (BRepMesh of every face,
each B-rep edge discretised), flat-shaded, one colour per face, edges in black, as a
PNG (pure Python: z-buffer rasteriser, zlib). Used by doc/make_pictures.sh.

usage: render_cad.py TESSELLATION.txt OUT.png [WIDTH HEIGHT [YAW PITCH]]
"""
import math
import struct
import sys
import zlib


def read(path):
    verts, tris, lines, face = [], [], [], 0
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            verts.append(tuple(map(float, t[1:4])))
        elif t[0] == "g":
            face = int(t[1])
        elif t[0] == "f":
            tris.append((int(t[1]), int(t[2]), int(t[3]), face))
        elif t[0] == "l":
            lines.append([int(x) for x in t[1:]])
    return verts, tris, lines


def colour(k):
    # golden-ratio hues, pastel
    h = (k * 0.618033988749895) % 1.0
    r, g, b = [abs(((h * 6 + o) % 6) - 3) - 1 for o in (0, 4, 2)]
    return [0.55 + 0.4 * min(1, max(0, c)) for c in (r, g, b)]


def main():
    src, out = sys.argv[1], sys.argv[2]
    W, H = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (900, 700)
    yaw, pitch = (float(sys.argv[5]), float(sys.argv[6])) if len(sys.argv) > 6 else (35.0, 25.0)
    verts, tris, lines = read(src)
    lo = [min(v[k] for v in verts) for k in range(3)]
    hi = [max(v[k] for v in verts) for k in range(3)]
    c = [(lo[k] + hi[k]) / 2 for k in range(3)]
    diag = math.dist(lo, hi)
    cy, sy, cp, sp = math.cos(math.radians(yaw)), math.sin(math.radians(yaw)), math.cos(math.radians(pitch)), math.sin(math.radians(pitch))

    def rotate(p):
        x, y, z = p[0] - c[0], p[1] - c[1], p[2] - c[2]
        x, y = cy * x - sy * y, sy * x + cy * y          # yaw about z
        y, z = cp * y - sp * z, sp * y + cp * z          # pitch about x
        return (x, y, z)                                  # y: depth, larger is farther

    R = [rotate(v) for v in verts]
    xs, zs = [r[0] for r in R], [r[2] for r in R]
    scale = 0.92 * min(W / (max(xs) - min(xs)), H / (max(zs) - min(zs)))
    mx, mz = (max(xs) + min(xs)) / 2, (max(zs) + min(zs)) / 2
    P = [(W / 2 + scale * (r[0] - mx), H / 2 - scale * (r[2] - mz), r[1]) for r in R]
    depth = [[1e300] * W for _ in range(H)]
    img = [[(1.0, 1.0, 1.0)] * W for _ in range(H)]
    light = (-0.45, -1.0, 0.7)                            # from the front, left, above
    ln = math.sqrt(sum(x * x for x in light))
    light = [x / ln for x in light]
    for a, b, d, face in tris:
        ra, rb, rc = R[a], R[b], R[d]
        u = [rb[k] - ra[k] for k in range(3)]
        v = [rc[k] - ra[k] for k in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        nn = math.sqrt(sum(x * x for x in n)) or 1.0
        shade = 0.3 + 0.7 * abs(sum(n[k] * light[k] for k in range(3))) / nn   # two-sided Lambert
        col = [min(1.0, x * shade) for x in colour(face)]
        pa, pb, pc = P[a], P[b], P[d]
        x0, x1 = max(0, int(min(pa[0], pb[0], pc[0]))), min(W - 1, int(max(pa[0], pb[0], pc[0])) + 1)
        y0, y1 = max(0, int(min(pa[1], pb[1], pc[1]))), min(H - 1, int(max(pa[1], pb[1], pc[1])) + 1)
        den = (pb[1] - pc[1]) * (pa[0] - pc[0]) + (pc[0] - pb[0]) * (pa[1] - pc[1])
        if abs(den) < 1e-12:
            continue
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                w0 = ((pb[1] - pc[1]) * (x - pc[0]) + (pc[0] - pb[0]) * (y - pc[1])) / den
                w1 = ((pc[1] - pa[1]) * (x - pc[0]) + (pa[0] - pc[0]) * (y - pc[1])) / den
                w2 = 1 - w0 - w1
                if w0 < 0 or w1 < 0 or w2 < 0:
                    continue
                z = w0 * pa[2] + w1 * pb[2] + w2 * pc[2]
                if z < depth[y][x]:
                    depth[y][x] = z
                    img[y][x] = col
    # edges: drawn where not hidden (small depth offset)
    eps = 0.01 * diag  # depth is in model units
    for poly in lines:
        for a, b in zip(poly, poly[1:]):
            pa, pb = P[a], P[b]
            steps = int(max(abs(pb[0] - pa[0]), abs(pb[1] - pa[1]))) + 1
            for s in range(steps + 1):
                t = s / steps
                x, y, z = [pa[k] + t * (pb[k] - pa[k]) for k in range(3)]
                for dx in (0, 1):
                    for dy in (0, 1):
                        xi, yi = int(x) + dx, int(y) + dy
                        if 0 <= xi < W and 0 <= yi < H and z <= depth[yi][xi] + eps:
                            img[yi][xi] = (0.05, 0.05, 0.05)
    raw = b"".join(b"\x00" + bytes(int(255 * ch) for px in row for ch in px) for row in img)
    png = b"\x89PNG\r\n\x1a\n"
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    open(out, "wb").write(png)


if __name__ == "__main__":
    main()
