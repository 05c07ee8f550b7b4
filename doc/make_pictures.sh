#!/usr/bin/env bash
# Remakes the pictures in doc/images from the command-line tool's own outputs.
# Needs: a build in build/ (README quick start), Debian's f3d, xvfb and imagemagick
#   apt-get install -y f3d xvfb imagemagick
# Usage: bash doc/make_pictures.sh [MESH_DIR]   (default ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
meshes=${1:-../shared/meshes}
tool=build/bin/quadpart
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# scene PATCHES.PLY LAYOUT.OBJ OUT.PLY: the patch-coloured mesh, every patch boundary
# of layout.obj as a black square tube (radius 0.4% of the bounding-box diagonal) and,
# on coarse meshes (fewer than 2500 faces), every mesh edge as a thin grey one. f3d 1.3
# draws one file, and its --edges would draw every edge of a dense mesh in black.
# patches.ply is binary little-endian (x y z double; uchar/int face list, uchar rgb,
# int patch), as the tool writes it.
scene() {
  python3 - "$1" "$2" "$3" <<'PY'
import math, struct, sys
ply, obj, out = sys.argv[1:4]
data = open(ply, 'rb').read()
end = data.index(b'end_header\n') + len(b'end_header\n')
header = data[:end].decode().split('\n')
assert 'format binary_little_endian 1.0' in header, 'patches.ply must be binary'
nv = int(next(l for l in header if l.startswith('element vertex')).split()[2])
nf = int(next(l for l in header if l.startswith('element face')).split()[2])
vs = [struct.unpack_from('<3d', data, end + 24 * i) for i in range(nv)]
fs, at = [], end + 24 * nv
for _ in range(nf):
    n, a, b, c, d, r, g, bl, _p = struct.unpack_from('<B4i3Bi', data, at); at += 24
    fs.append(((a, b, c, d), (r, g, bl)))
lo = [min(p[k] for p in vs) for k in range(3)]; hi = [max(p[k] for p in vs) for k in range(3)]
diag = math.dist(lo, hi)
def tube(p, q, rad, colour):
    t = [q[k] - p[k] for k in range(3)]; n = math.sqrt(sum(x * x for x in t)) or 1.0; t = [x / n for x in t]
    a = (1, 0, 0) if abs(t[0]) < 0.9 else (0, 1, 0)
    u = [t[1]*a[2]-t[2]*a[1], t[2]*a[0]-t[0]*a[2], t[0]*a[1]-t[1]*a[0]]; n = math.sqrt(sum(x * x for x in u)); u = [x / n for x in u]
    v = [t[1]*u[2]-t[2]*u[1], t[2]*u[0]-t[0]*u[2], t[0]*u[1]-t[1]*u[0]]
    base = len(vs)
    for e, s in ((p, -1), (q, 1)):
        for su, sv in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            vs.append(tuple(e[k] + rad * (s * t[k] + su * u[k] + sv * v[k]) for k in range(3)))
    for k in range(4):
        k1 = (k + 1) % 4
        fs.append(((base + k, base + k1, base + 4 + k1, base + 4 + k), colour))
    fs.append(((base + 3, base + 2, base + 1, base), colour)); fs.append(((base + 4, base + 5, base + 6, base + 7), colour))
if nf < 2500:
    edges = sorted({tuple(sorted((q[k], q[(k + 1) % 4]))) for q, _ in fs[:nf] for k in range(4)})
    for i, j in edges: tube(vs[i], vs[j], 0.0007 * diag, (90, 90, 90))
ov = []
for l in open(obj):
    w = l.split()
    if w and w[0] == 'v': ov.append(tuple(map(float, w[1:4])))
    elif w and w[0] == 'l':
        chain = [int(i) - 1 for i in w[1:]]
        for i, j in zip(chain, chain[1:]): tube(ov[i], ov[j], 0.004 * diag, (15, 15, 15))
with open(out, 'wb') as f:
    f.write((f'ply\nformat binary_little_endian 1.0\nelement vertex {len(vs)}\nproperty double x\nproperty double y\n'
             f'property double z\nelement face {len(fs)}\nproperty list uchar int vertex_indices\nproperty uchar red\n'
             'property uchar green\nproperty uchar blue\nend_header\n').encode())
    f.write(b''.join(struct.pack('<3d', *p) for p in vs))
    f.write(b''.join(struct.pack('<B4i3B', 4, *q, *c) for q, c in fs))
PY
}

# render PATCHES.PLY LAYOUT.OBJ PNG [LABEL]: the scene above, shaded, face colours as
# written (--comp=-2: direct RGB), anti-aliased.
render() {
  local scene_ply="${3%.png}_scene.ply"
  scene "$1" "$2" "$scene_ply"
  xvfb-run -a f3d --output="$3" --cells --scalars=RGB --comp=-2 --bg-color=1,1,1 --fxaa --camera-view-angle=24 \
    --camera-azimuth-angle=40 --camera-elevation-angle=30 --resolution=640,520 "$scene_ply" >/dev/null 2>&1
  if [ -n "${4:-}" ]; then
    convert "$3" -gravity North -background white -splice 0x34 -pointsize 22 -annotate +0+6 "$4" "$3"
  fi
}

side_by_side() {  # side_by_side MESH OUT.png PIPELINE...
  local mesh=$1 out=$2; shift 2
  local name; name=$(basename "$mesh"); name=${name%.*}
  local pngs=()
  for p in "$@"; do
    "$tool" partition "$mesh" --pipeline "$p" --out "$work/$name-$p" >/dev/null
    local g; g=$(python3 -c "import json;r=json.load(open('$work/$name-$p/report.json'));print(f\"{r['patches']} partitions\" if r['pipeline']=='bimonotone' else f\"{r['patches']} patches, G_W {r['global_cost']:.1f}\")")
    render "$work/$name-$p/patches.ply" "$work/$name-$p/layout.obj" "$work/$name-$p.png" "$name: $p ($g)"
    pngs+=("$work/$name-$p.png")
  done
  convert "${pngs[@]}" +append -strip -colors 256 "$out"
  echo "wrote $out"
}

side_by_side "$meshes/fandisk_pmp.off" doc/images/fandisk_mcg_sc.png mcg sc
side_by_side "$meshes/fandisk_pmp.off" doc/images/fandisk_mcg_sc_pf.png mcg sc pf
side_by_side "$meshes/joint.obj" doc/images/joint_mcg_pf.png mcg pf
side_by_side "$meshes/bolt.obj" doc/images/bolt_mcg_pf.png mcg pf
# The four partitioners of the thesis side by side.
side_by_side "$meshes/drillhole.off" doc/images/drillhole_mcg_pf_enum_bimonotone.png mcg pf enum bimonotone
side_by_side "$meshes/fandisk_pmp.off" doc/images/fandisk_mcg_pf_enum_bimonotone.png mcg pf enum bimonotone

# Deviation of the pf layout's interpolating B-splines from the mesh (vertex colours).
"$tool" partition "$meshes/fandisk_pmp.off" --pipeline pf --fit --out "$work/fit" >/dev/null
xvfb-run -a f3d --output=doc/images/fandisk_pf_deviation.png --scalars=RGB --comp=-2 --bg-color=1,1,1 \
  --camera-azimuth-angle=40 --camera-elevation-angle=30 --resolution=640,520 "$work/fit/deviation.ply" >/dev/null 2>&1
convert doc/images/fandisk_pf_deviation.png -gravity North -pointsize 22 -annotate +0+8 \
  "fandisk_pmp: pf, distance of the B-splines to the mesh" doc/images/fandisk_pf_deviation.png
echo "wrote doc/images/fandisk_pf_deviation.png"

# G_W by pf stage on the CAD meshes (report.json: reference.mcg and stages[*]), as
# G_W per path, the mean path cost F(W) of thesis 4.1. Drawn as SVG (no plotting
# library needed) and rasterised by ImageMagick.
gw_args=()
for m in fandisk_pmp.off fandisk_qex.obj drillhole.off joint.obj bolt.obj lamp.obj; do
  n=${m%.*}
  "$tool" partition "$meshes/$m" --pipeline pf --out "$work/gw-$n" >/dev/null
  gw_args+=("$n=$work/gw-$n/report.json")
done
python3 - "$work/gw_by_stage.svg" "${gw_args[@]}" <<'PY'
import json, sys, math
# usage: gw.py OUT.svg name=report.json ...
out = sys.argv[1]
rows = []
for a in sys.argv[2:]:
    name, path = a.split('=', 1)
    r = json.load(open(path))
    st = {s['name']: s for s in r['stages']}
    mcg = r['reference']['mcg']
    vals = [mcg['global_cost'] / mcg['paths']] + [st[k]['global_cost'] / st[k]['paths']
            for k in ('tracing', 'path_flipping', 'flat_path_removal')]
    rows.append((name, vals))
labels = ['MCG (Eppstein, report reference)', 'pf tracing (SC + feature curves)', 'pf path flipping', 'pf flat-path removal']
colours = ['#9e9e9e', '#4c78a8', '#f58518', '#54a24b']
W, H = 1000, 560
left, right, top, bottom = 80, 20, 70, 110
lo = min(min(v) for _, v in rows); hi = max(0.0, max(max(v) for _, v in rows))
lo = math.floor(lo); hi = math.ceil(hi) if hi > 0 else 0
def y(v): return top + (hi - v) / (hi - lo) * (H - top - bottom)
s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}">',
     f'<rect x="0" y="0" width="{W}" height="{H}" fill="white"/>',
     f'<text x="{W/2}" y="28" font-family="DejaVu Sans" font-size="20" text-anchor="middle">'
     'G_W per path (mean path cost, thesis 4.1) after each pf stage; lower is better</text>']
for t in range(int(lo), int(hi) + 1):
    s.append(f'<line x1="{left}" y1="{y(t):.1f}" x2="{W-right}" y2="{y(t):.1f}" stroke="{"#000000" if t == 0 else "#dddddd"}" stroke-width="{1.5 if t == 0 else 1}"/>')
    s.append(f'<text x="{left-8}" y="{y(t)+5:.1f}" font-family="DejaVu Sans" font-size="14" text-anchor="end">{t}</text>')
gw = (W - left - right) / len(rows)
bw = gw * 0.8 / 4
for i, (name, vals) in enumerate(rows):
    x0 = left + i * gw + gw * 0.1
    for k, v in enumerate(vals):
        ya, yb = sorted((y(0), y(v)))
        s.append(f'<rect x="{x0 + k*bw:.1f}" y="{ya:.1f}" width="{bw-2:.1f}" height="{max(yb-ya, 0.5):.1f}" fill="{colours[k]}"/>')
        ty = yb + 14 if v < 0 else ya - 4
        s.append(f'<text x="{x0 + k*bw + bw/2 - 1:.1f}" y="{ty:.1f}" font-family="DejaVu Sans" font-size="10" text-anchor="middle">{v:.2f}</text>')
    s.append(f'<text x="{left + i*gw + gw/2:.1f}" y="{y(lo)+24:.1f}" font-family="DejaVu Sans" font-size="15" text-anchor="middle">{name}</text>')
ly = H - 40
for k, l in enumerate(labels):
    lx = left + [0, 280, 555, 715][k]
    s.append(f'<rect x="{lx}" y="{ly-12}" width="16" height="16" fill="{colours[k]}"/>')
    s.append(f'<text x="{lx+22}" y="{ly+2}" font-family="DejaVu Sans" font-size="14">{l}</text>')
s.append('</svg>')
open(out, 'w').write('\n'.join(s))
for name, vals in rows: print(name, ' '.join(f'{v:.3f}' for v in vals))
PY
convert "$work/gw_by_stage.svg" doc/images/gw_by_stage.png
echo "wrote doc/images/gw_by_stage.png"
