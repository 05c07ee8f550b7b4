#!/bin/sh
# File names are bytes, not UTF-8: a mesh and a feature file whose names hold the byte
# 0xFF are read, and report.json / check --json written (nlohmann::json threw
# type_error 316, an internal error, found by fuzz_parameters).   QP MESH OUT
set -e
qp=$1; out=$3/non_utf8
mkdir -p "$out"
name=$(printf 'mesh_\377.off')
cp "$2" "$out/$name"
: > "$out/$(printf 'features_\377.txt')"
"$qp" check --json "$out/$name" > "$out/check.json"
"$qp" partition "$out/$name" --pipeline pf --set "features=$out/$(printf 'features_\377.txt')" --out "$out/p"
grep -q '"features"' "$out/p/report.json"
