#!/usr/bin/env bash
# Remakes doc/images/fandisk_pf_solid.png: the solid OpenCASCADE opens from the tool's
# surfaces.step (pf, interpolation, fandisk_pmp), its faces meshed by OpenCASCADE and its
# B-rep edges drawn in black, rendered by doc/render_cad.py; prints what the reader made
# of the file (solids, shells, faces, edges, free edges, tolerances, volume).
# Needs: a build with the tests in build/ (OpenCASCADE found: build/bin/quadpart_occt_check), python3.
# Usage: bash doc/make_cad_picture.sh [MESH_DIR]   (default ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
meshes=${1:-../shared/meshes}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/bin/quadpart partition "$meshes/fandisk_pmp.off" --pipeline pf --fit --out "$work/pf" > /dev/null
build/bin/quadpart_occt_check "$work/pf/surfaces.step" "$meshes/fandisk_pmp.off"
build/bin/quadpart_occt_check --tessellate "$work/pf/surfaces.step" "$work/tessellation.txt"
python3 doc/render_cad.py "$work/tessellation.txt" doc/images/fandisk_pf_solid.png 900 700 150 30
echo "wrote doc/images/fandisk_pf_solid.png"
