#!/usr/bin/env bash
# Runs the six pipelines on every mesh of a folder and checks, for issue "layout
# completion": each run exits 0 with valid: true, and patch_id.txt is identical to a
# baseline run (BASELINE/<mesh>/<pipeline>/patch_id.txt) for mcg emg sc pf bimonotone
# wherever the baseline was valid.
#   usage: doc/check_completion_baseline.sh QUADPART_BINARY MESH_DIR BASELINE_DIR OUT_DIR
set -u
qp=$1 meshes=$2 base=$3 out=$4
fail=0
for mesh in "$meshes"/*.obj "$meshes"/*.off; do
  [ -e "$mesh" ] || continue
  name=$(basename "${mesh%.*}")
  for p in mcg emg sc pf enum bimonotone; do
    dir=$out/$name/$p
    mkdir -p "$out/$name"
    "$qp" partition "$mesh" --pipeline "$p" --out "$dir" > "$dir.log" 2>&1
    rc=$?
    valid=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['valid'])" "$dir/report.json" 2>/dev/null)
    cut=$(python3 -c "import json,sys; c=json.load(open(sys.argv[1])).get('completion',{}); print(c.get('regions_cut','-'), c.get('paths_added','-'))" "$dir/report.json" 2>/dev/null)
    same=n/a
    bvalid=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['valid'])" "$base/$name/$p/report.json" 2>/dev/null)
    if [ "$p" != enum ] && [ "$bvalid" = True ]; then
      if cmp -s "$dir/patch_id.txt" "$base/$name/$p/patch_id.txt"; then same=identical; else same=DIFFERENT; fail=1; fi
    fi
    [ "$rc" = 0 ] && [ "$valid" = True ] || fail=1
    printf '%-22s %-10s exit %s valid %-5s baseline_valid %-5s patch_id %-9s completion(regions,paths) %s\n' \
      "$name" "$p" "$rc" "$valid" "${bvalid:-?}" "$same" "$cut"
  done
done
[ $fail = 0 ] && echo "ALL HOLD" || echo "SOME FAIL"
exit $fail
