#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (test/fuzz/corpus/<target>/).

    python3 test/fuzz/make_corpus.py build/bin/quadpart

The quad meshes come from `quadpart generate` (box, grid, torus, lshape, cross, sample)
and a few hand-written tiny ones; each is written as OFF, OBJ and PLY in the variants the
readers take (ASCII with comments, colours, CRLF, OBJ v/vt/vn and negative indices,
binary PLY in both byte orders with extra properties). The pipeline inputs use the byte
encoding of fuzz_pipelines.cpp / fuzz_soup.h.
"""
import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")
PIPELINES = ["mcg", "emg", "sc", "pf", "enum", "bimonotone"]


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    points = []
    for _ in range(nv):
        points.append(tuple(float(w) for w in words[pos:pos + 3]))
        pos += 3
    faces = []
    for _ in range(nf):
        n = int(words[pos])
        faces.append([int(w) for w in words[pos + 1:pos + 1 + n]])
        pos += 1 + n
    return points, faces


def fmt(x):
    return repr(float(x))


def as_off(points, faces, colours=False, crlf=False):
    nl = "\r\n" if crlf else "\n"
    out = ["OFF", "# a comment", "%d %d 0" % (len(points), len(faces))]
    out += [" ".join(fmt(c) for c in p) for p in points]
    for f in faces:
        line = "%d %s" % (len(f), " ".join(map(str, f)))
        out.append(line + (" 255 0 0" if colours else ""))
    return (nl.join(out) + nl).encode()


def as_obj(points, faces, negative=False, with_vt=False):
    out = ["# exported", "o mesh", "g group", "s off", "usemtl none"]
    out += ["v " + " ".join(fmt(c) for c in p) for p in points]
    if with_vt:
        out += ["vt 0 0", "vn 0 0 1"]
    for f in faces:
        if negative:
            idx = [str(v - len(points)) for v in f]
        else:
            idx = [str(v + 1) for v in f]
        if with_vt:
            idx = [i + "/1/1" for i in idx]
        out.append("f " + " ".join(idx))
    return ("\n".join(out) + "\n").encode()


def as_ply(points, faces, fmt_name="ascii", extra=False):
    header = ["ply", "format %s 1.0" % fmt_name, "comment fuzz seed",
              "element vertex %d" % len(points), "property double x", "property double y", "property double z"]
    if extra:
        header.append("property uchar red")
    header += ["element face %d" % len(faces), "property list uchar int vertex_indices"]
    if extra:
        header.append("property float quality")
    header.append("end_header")
    head = ("\n".join(header) + "\n").encode()
    if fmt_name == "ascii":
        body = []
        for p in points:
            body.append(" ".join(fmt(c) for c in p) + (" 7" if extra else ""))
        for f in faces:
            body.append("%d %s" % (len(f), " ".join(map(str, f))) + (" 0.5" if extra else ""))
        return head + ("\n".join(body) + "\n").encode()
    e = "<" if fmt_name == "binary_little_endian" else ">"
    body = b""
    for p in points:
        body += struct.pack(e + "ddd", *p) + (struct.pack(e + "B", 7) if extra else b"")
    for f in faces:
        body += struct.pack(e + "B", len(f)) + struct.pack(e + "%di" % len(f), *f)
        body += struct.pack(e + "f", 0.5) if extra else b""
    return head + body


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def generated(qp, shape, k):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "m.off")
        subprocess.run([qp, "generate", shape, path, "--k", str(k)], check=True, stdout=subprocess.DEVNULL)
        return read_off(path)


def main():
    qp = sys.argv[1] if len(sys.argv) > 1 else "build/bin/quadpart"
    meshes = {
        "quad": ([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [[0, 1, 2, 3]]),
        "huge": ([(1e308, 0, 0), (-1e308, 0, 0), (1e308, 1e308, 0), (0, -1e308, 1e308)], [[0, 1, 2, 3]]),
        "tiny": ([(0, 0, 0), (1e-300, 0, 0), (1e-300, 1e-300, 0), (0, 1e-300, 0)], [[0, 1, 2, 3]]),
        "mixed": ([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (2, 0, 0)], [[0, 1, 2, 3], [1, 4, 2]]),
        "grid": generated(qp, "grid", 2),
        "box": generated(qp, "box", 1),
        "box2": generated(qp, "box", 2),
        "torus": generated(qp, "torus", 3),
        "lshape": generated(qp, "lshape", 0),
    }
    # (a) read_mesh: prefix byte 0 .off, 1 .obj, 2 .ply
    for name, (p, f) in meshes.items():
        write("read_mesh", name + "_off", b"\x00" + as_off(p, f))
        write("read_mesh", name + "_obj", b"\x01" + as_obj(p, f))
        write("read_mesh", name + "_ply", b"\x02" + as_ply(p, f))
    p, f = meshes["box"]
    write("read_mesh", "box_off_colours_crlf", b"\x00" + as_off(p, f, colours=True, crlf=True))
    write("read_mesh", "box_obj_negative", b"\x01" + as_obj(p, f, negative=True))
    write("read_mesh", "box_obj_vt_vn", b"\x01" + as_obj(p, f, with_vt=True))
    write("read_mesh", "box_ply_extra", b"\x02" + as_ply(p, f, extra=True))
    write("read_mesh", "box_ply_le", b"\x02" + as_ply(p, f, "binary_little_endian"))
    write("read_mesh", "box_ply_be", b"\x02" + as_ply(p, f, "binary_big_endian", extra=True))
    write("read_mesh", "grid_ply_le_extra", b"\x02" + as_ply(*meshes["grid"], "binary_little_endian", extra=True))
    write("read_mesh", "quad_obj_nul", b"\x01" + as_obj(*meshes["quad"]) + b"\x00")
    write("read_mesh", "quad_off_nan", b"\x00" + as_off(*meshes["quad"]).replace(b"1.0 1.0", b"nan 1.0"))

    # (b) pipelines: pipeline, flags, shape kind, a, b, c, scale code, shift code, edits.
    def soup(pipeline, flags, kind, a=0, b=0, c=0, scale=0, shift=0, edits=b""):
        return bytes([pipeline, flags, kind, a, b, c, scale & 0xFF, shift & 0xFF]) + edits
    for i, name in enumerate(PIPELINES):
        write("pipelines", name + "_box", soup(i, 1, 2, 1))
        write("pipelines", name + "_lshape_fit", soup(i, 1, 3))
        write("pipelines", name + "_cross", soup(i, 0, 4))
        write("pipelines", name + "_grid_huge", soup(i, 1, 1, 3, 2, scale=126))
        write("pipelines", name + "_box_tiny", soup(i, 3, 9, 1, 2, 0, scale=-125))
        write("pipelines", name + "_box_shift", soup(i, 1, 2, 1, shift=7))
    write("pipelines", "mcg_torus", soup(0, 0, 5, 2, 1))
    write("pipelines", "pf_two_boxes_random", soup(3, 4, 6))
    write("pipelines", "sc_stair", soup(2, 1, 7))
    write("pipelines", "emg_ring", soup(1, 0, 8))
    # edits: 0 special value (v16, axis, value index), 1 copy, 2 corner, 3 flip, 4 erase, 5 add, 6 raw vertex, 7 jitter
    write("pipelines", "mcg_box_nan", soup(0, 0, 2, 1, edits=bytes([0, 3, 0, 1, 18])))
    write("pipelines", "mcg_box_1e308", soup(0, 1, 2, 1, edits=bytes([0, 0, 0, 0, 5, 0, 1, 0, 1, 6])))
    write("pipelines", "pf_box_repeat", soup(3, 1, 2, 2, edits=bytes([1, 0, 0, 1, 0])))
    write("pipelines", "sc_box_flip", soup(2, 0, 2, 1, edits=bytes([3, 2, 0])))
    write("pipelines", "emg_box_erase", soup(1, 1, 2, 1, edits=bytes([4, 0, 0])))
    write("pipelines", "bimonotone_grid_jitter", soup(5, 1, 1, 4, 4, edits=bytes([7, 5, 0, 3, 10, 20, 30])))
    write("pipelines", "raw_quad", soup(0, 1, 0, 3, 1, 0, edits=b"") + bytes([0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0]) +
          bytes([0, 1, 2, 3]))

    # (c) feature_edges: edges of make_subdivided_box(3), as pf's features file.
    p, f = generated(qp, "box", 3)
    edges = []
    for face in f:
        for k in range(4):
            a, b = face[k], face[(k + 1) % 4]
            if (b, a) not in edges and (a, b) not in edges:
                edges.append((a, b))
    write("feature_edges", "empty", b"")
    write("feature_edges", "one", ("%d %d\n" % edges[0]).encode())
    write("feature_edges", "ring", ("# a ring\n\n" + "".join("%d %d\n" % e for e in edges[:12])).encode())
    write("feature_edges", "crlf", "".join("%d %d\r\n" % e for e in edges[20:26]).encode())
    write("feature_edges", "not_edge", b"0 55\n")
    write("feature_edges", "bad", b"0 1\n2 x\n")
    write("feature_edges", "big", b"4294967296 1\n")

    # (d) parameters: --set assignments, one a line.
    for i, text in enumerate([
            "alpha=0.5", "gamma=1e-6\nseed=42", "search=random\nseed=4294967295", "epsilon=180",
            "feature_curve_angle=45\nmin_feature_length=3", "chi=64\nmax_graphs=1\nthreads=2\ntime_limit_s=0.5",
            "nonflatness=0.3\nshape=0.6\nplanarity=0", "fit=approximate\ncontrol_ratio=1", "features=none.txt",
            "eta=-1e300", "alpha=nan", "bogus=1", "=", "alpha", "min_feature_length=99999999999999999999"]):
        write("parameters", "set_%02d" % i, text.encode())


if __name__ == "__main__":
    main()
