#!/usr/bin/env python3
"""The CAD export checked on many meshes: `quadpart partition MESH --pipeline P --fit
--set fit=F` for every mesh x pipeline x fit method, then surfaces.step and surfaces.igs
read by OpenCASCADE (build/bin/quadpart_occt_check, no sewing). Prints one line per file
and a summary; writes results.json into OUT.

Closed components must give one valid solid each, no free edge, edge and vertex
tolerances <= 1e-7 of the bounding-box diagonal and a volume within 1 % of the mesh's;
components with boundary one open shell each whose free edges are the B-rep's boundary
edges (report.json fit.brep.boundary_edges) forming the mesh's boundary loops.
Tolerance and volume are reported apart for layouts with and without T-junctions (the
surfaces of T-junction sides share their boundary curves only once they are fitted
boundary-first).

usage: cad_matrix.py BUILD_DIR OUT [MESH ...]   (default: ../shared/meshes and the
generated meshes of quadpart_occt_check --generate)
"""
import glob
import json
import os
import subprocess
import sys
import time

PIPELINES = ["mcg", "emg", "sc", "pf", "enum"]
FITS = ["interpolate", "approximate"]


def run(cmd, timeout):
    t = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout, p.stderr, time.time() - t
    except subprocess.TimeoutExpired:
        return -1, "", "timeout", time.time() - t


def main():
    build, out = sys.argv[1], sys.argv[2]
    qp, check = os.path.join(build, "bin", "quadpart"), os.path.join(build, "bin", "quadpart_occt_check")
    os.makedirs(out, exist_ok=True)
    meshes = sys.argv[3:]
    if not meshes:
        gen = os.path.join(out, "generated")
        os.makedirs(gen, exist_ok=True)
        subprocess.run([check, "--generate", gen], check=True)
        shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "meshes")
        meshes = sorted(glob.glob(os.path.join(shared, "*.off")) + glob.glob(os.path.join(shared, "*.obj"))) + \
            sorted(glob.glob(os.path.join(gen, "*.off")))
    results = []
    for mesh in meshes:
        name = os.path.basename(mesh)
        for pipeline in PIPELINES:
            for fit in FITS:
                d = os.path.join(out, "runs", f"{name}.{pipeline}.{fit}")
                rc, so, se, secs = run([qp, "partition", mesh, "--pipeline", pipeline, "--fit", "--set", f"fit={fit}",
                                        "--out", d], 1800)
                row = {"mesh": name, "pipeline": pipeline, "fit": fit, "rc": rc, "seconds": round(secs, 1)}
                rep_path = os.path.join(d, "report.json")
                if rc != 0 or not os.path.exists(rep_path):
                    row["error"] = (se.strip().splitlines() or ["?"])[-1]
                    results.append(row)
                    print(f"{name:28s} {pipeline:5s} {fit:11s} partition failed rc={rc}: {row['error']}", flush=True)
                    continue
                rep = json.load(open(rep_path))
                f = rep.get("fit", {})
                if "brep" not in f:
                    row["error"] = f.get("error", "no fit")
                    results.append(row)
                    print(f"{name:28s} {pipeline:5s} {fit:11s} not fitted: {row['error']}", flush=True)
                    continue
                diag = f["bbox_diagonal"]
                row.update({"t_junctions": rep["t_junctions"], "patches": rep["patches"], "brep": f["brep"],
                            "g0_max_rel": f["continuity"]["g0_gap"]["max"] / diag,
                            "whole_side_g0_max_rel": f["continuity"]["whole_sides"]["g0_gap"]["max"] / diag})
                for fmt in ["step", "igs"]:
                    rc2, so2, se2, _ = run([check, os.path.join(d, "surfaces." + fmt), mesh, rep_path], 600)
                    if rc2 not in (0, 3):
                        row[fmt] = {"error": se2.strip()[-200:] or f"rc {rc2}"}
                        print(f"{name:28s} {pipeline:5s} {fit:11s} {fmt:4s} NOT READ", flush=True)
                        continue
                    c = json.loads(so2.strip().splitlines()[-1])
                    o, m = c["occt"], c["mesh"]
                    b = f["brep"]
                    closed = b["closed_shells"]
                    tol = max(o["max_edge_tolerance"], o["max_vertex_tolerance"]) / m["diagonal"]
                    vol = o["volume"] / abs(m["volume"]) - 1 if b["open_shells"] == 0 and m["volume"] != 0 else None
                    topo_ok = (o["solids"] == closed and o["shells"] == closed + b["open_shells"] and
                               o["faces"] == b["faces"] and o["edges"] == b["edges"] and
                               o["free_edges"] == b["boundary_edges"] and o["other_edges"] == 0 and
                               o["free_wires"] == m["boundary_loops"] and o["valid"])
                    # the checker's verdict: tolerances within the fit's G0 gap where T-junction
                    # sides were fitted apart (test/tools/occt_check.cpp)
                    r = {"occt": o, "tol_rel": tol, "volume_rel_error": vol, "topology_ok": topo_ok,
                         "checker_failures": c.get("checks", {}).get("failures"),
                         "checker_messages": se2.strip().splitlines(),
                         "tol_ok": tol <= 1e-7, "volume_ok": vol is None or (o["volume"] > 0 and abs(vol) <= 0.01)}
                    row[fmt] = r
                    vs = "   -   " if vol is None else f"{100 * vol:+7.3f}%"
                    print(f"{name:28s} {pipeline:5s} {fit:11s} {fmt:4s} tj={rep['t_junctions']:4d} "
                          f"solids={o['solids']:2d} shells={o['shells']:2d} faces={o['faces']:4d} free={o['free_edges']:3d} "
                          f"loops={o['free_wires']:2d} valid={int(o['valid'])} tol={tol:.1e} vol={vs} "
                          f"{'ok' if topo_ok else 'TOPOLOGY'} {'ok' if r['tol_ok'] else 'TOL'} "
                          f"{'ok' if r['volume_ok'] else 'VOLUME'} g0={row['g0_max_rel']:.1e} "
                          f"checker={r['checker_failures']}", flush=True)
                results.append(row)
    json.dump(results, open(os.path.join(out, "results.json"), "w"), indent=1)
    # summary: with and without T-junctions
    for label, sel in [("no T-junctions", lambda r: r.get("t_junctions", 1) == 0),
                       ("with T-junctions", lambda r: r.get("t_junctions", 0) > 0)]:
        files = [r[fmt] for r in results if "brep" in r and sel(r) for fmt in ("step", "igs") if "occt" in r.get(fmt, {})]
        if not files:
            continue
        print(f"{label}: {len(files)} files; topology ok {sum(x['topology_ok'] for x in files)}, "
              f"tolerance ok {sum(x['tol_ok'] for x in files)}, volume ok {sum(x['volume_ok'] for x in files)}; "
              f"max tol/diag {max(x['tol_rel'] for x in files):.2e}; max |volume error| "
              f"{max([abs(x['volume_rel_error']) for x in files if x['volume_rel_error'] is not None] or [0]) * 100:.3f}%")
    files = [r[fmt] for r in results if "brep" in r for fmt in ("step", "igs") if "occt" in r.get(fmt, {})]
    print(f"checker verdict (tolerance <= 1e-7 diag, or <= 1.01 G0 gap at T-junction sides fitted apart): "
          f"{sum(1 for x in files if x['checker_failures'] == 0)} of {len(files)} files pass")
    failed = [r for r in results if "brep" not in r or any("occt" not in r.get(fmt, {}) for fmt in ("step", "igs"))]
    print(f"{len(results)} runs, {len(failed)} without both files read")


if __name__ == "__main__":
    main()
