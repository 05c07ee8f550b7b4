// quadpart: the command-line tool (doc/command_line.md).
//
//   quadpart check MESH [--json]
//   quadpart base-complex MESH --out DIR
//   quadpart generate SHAPE FILE [--k N]
//   quadpart demo --out DIR
//   quadpart partition MESH --pipeline NAME [--set key=value]... [--fit] --out DIR
//   quadpart partition MESH... --pipeline NAME [--set key=value]... [--fit] --out DIR [--jobs N]
//   quadpart parameters [--markdown]
//
// Exit codes: 0 success, 2 invalid input or arguments (one line naming the offending
// element on stderr), 1 an unexpected internal error.
#include "cli.h"
#include "cli_common.h"

#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_patch_layout.h>
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/structure/base_complex.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace quadpart;

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

ordered_json histogram_json(const std::map<int, std::size_t>& h) {
  ordered_json j = ordered_json::object();
  for (const auto& kv : h) j[std::to_string(kv.first)] = kv.second;
  return j;
}

ordered_json report_json(const Quad_mesh_report& r) {
  ordered_json j;
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["pure_quad"] = r.pure_quad;
  j["manifold"] = r.edge_manifold && r.vertex_manifold;
  j["edge_manifold"] = r.edge_manifold;
  j["vertex_manifold"] = r.vertex_manifold;
  j["orientable"] = r.orientable;
  j["consistently_oriented"] = r.consistently_oriented;
  j["boundary_loops"] = r.boundary_loops;
  j["boundary_edges"] = r.boundary_edges;
  j["components"] = r.components;
  j["euler_characteristic"] = r.euler_characteristic;
  j["genus"] = r.genus;
  j["extraordinary_vertices"] = r.extraordinary_vertices;
  j["boundary_extraordinary_vertices"] = r.boundary_extraordinary_vertices;
  j["valence_histogram"] = histogram_json(r.extraordinary_valence_histogram);
  j["interior_valence_histogram"] = histogram_json(r.interior_valence_histogram);
  j["boundary_valence_histogram"] = histogram_json(r.boundary_valence_histogram);
  j["degenerate_faces"] = r.degenerate_faces;
  j["isolated_vertices"] = r.isolated_vertices;
  j["structured_tori"] = r.structured_tori;
  j["valid"] = r.valid;
  j["error"] = r.valid ? ordered_json(nullptr) : ordered_json(r.message);
  return j;
}

void print_report_text(const std::string& file, const Quad_mesh_report& r) {
  auto yn = [](bool b) { return b ? "yes" : "no"; };
  std::cout << file << "\n"
            << "  vertices               " << r.vertices << "\n"
            << "  faces                  " << r.faces << "\n"
            << "  pure quad              " << yn(r.pure_quad) << "\n"
            << "  manifold               " << yn(r.edge_manifold && r.vertex_manifold) << "\n"
            << "  orientable             " << yn(r.orientable && r.consistently_oriented) << "\n"
            << "  boundary loops         " << r.boundary_loops << "\n"
            << "  components             " << r.components << "\n"
            << "  genus                  " << r.genus << "\n"
            << "  extraordinary vertices " << r.extraordinary_vertices;
  if (!r.extraordinary_valence_histogram.empty()) {
    std::cout << " (valence";
    for (const auto& kv : r.extraordinary_valence_histogram) std::cout << " " << kv.first << ":" << kv.second;
    std::cout << ")";
  }
  if (r.boundary_extraordinary_vertices) std::cout << ", " << r.boundary_extraordinary_vertices << " on the boundary";
  std::cout << "\n";
  if (r.degenerate_faces) std::cout << "  zero-area faces        " << r.degenerate_faces << "\n";
  if (r.isolated_vertices) std::cout << "  isolated vertices      " << r.isolated_vertices << "\n";
  if (r.structured_tori) std::cout << "  structured tori        " << r.structured_tori << " (completed by extra paths)\n";
  std::cout << "  valid input            " << (r.valid ? "yes" : "no: " + r.message) << "\n";
}

int run_check(const std::string& path, bool json) {
  // Polygons are read so that the report counts them; the check then refuses them.
  Read_options options;
  options.allow_polygons = true;
  Polygon_soup soup = read_polygon_soup(path, options);  // Invalid_input for missing/unreadable/malformed
  Quad_mesh_report r = check_quad_mesh(soup);
  if (json) {
    ordered_json j;
    j["file"] = path;
    j.update(report_json(r));
    std::cout << cli::json_text(j) << std::endl;
  } else {
    print_report_text(path, r);
  }
  if (!r.valid) {
    std::cerr << "quadpart: invalid input '" << path << "': " << r.message << std::endl;
    return 2;
  }
  return 0;
}

struct Base_complex_summary {
  std::size_t separatrices, junctions, patches, truncated, to_boundary;
};

Base_complex_summary write_base_complex(const Quad_mesh& m, const std::string& dir, ordered_json& out, bool ascii) {
  const Quad_topology& t = m.topology;
  auto t0 = Clock::now();
  Base_complex bc = compute_base_complex(m);
  double ms = ms_since(t0);
  Base_complex_summary s{bc.separatrices.size(), bc.junctions.size(), static_cast<std::size_t>(bc.num_patches), 0, 0};
  std::vector<std::vector<index_t>> chains;
  for (const Separatrix& sep : bc.separatrices) {
    if (sep.end == Separatrix_end::self_crossing) ++s.truncated;
    if (sep.end == Separatrix_end::boundary) ++s.to_boundary;
    std::vector<index_t> c;
    for (index_t j = 0; j <= sep.length(); ++j) c.push_back(sep.vertex(t, j));
    chains.push_back(std::move(c));
  }
  cli::make_directory(dir);
  write_patches_ply(dir + "/base_complex.ply", m, bc.face_patch,
                    ascii ? Ply_format::ascii : Ply_format::binary_little_endian);
  write_polylines_obj(dir + "/separatrices.obj", m, chains);
  out["separatrices"] = s.separatrices;
  out["ordinary_junctions"] = s.junctions;
  out["patches"] = s.patches;
  out["self_crossing_separatrices"] = s.truncated;
  out["separatrices_to_boundary"] = s.to_boundary;
  out["timings_ms"] = {{"base_complex", ms}};
  cli::write_json(dir + "/base_complex.json", out);
  return s;
}

int run_base_complex(const std::string& path, const std::string& dir, bool ascii = false) {
  cli::check_output_folder(dir);
  auto t0 = Clock::now();
  Polygon_soup soup = read_polygon_soup(path);
  double read_ms = ms_since(t0);
  Quad_mesh_report r;
  Quad_mesh m = make_quad_mesh(std::move(soup), &r);
  ordered_json j;
  j["schema_version"] = 1;
  j["input"] = {{"file", path}, {"vertices", r.vertices}, {"faces", r.faces},
                {"extraordinary_vertices", r.extraordinary_vertices}, {"boundary_loops", r.boundary_loops},
                {"genus", r.genus}};
  j["read_ms"] = read_ms;
  Base_complex_summary s = write_base_complex(m, dir, j, ascii);
  std::cout << path << ": " << s.separatrices << " separatrices, " << s.junctions << " ordinary junctions, "
            << s.patches << " base-complex patches; wrote " << dir << "/{base_complex.ply,separatrices.obj,base_complex.json}\n";
  return 0;
}

int run_generate(const std::string& shape, const std::string& file, int k) {
  cli::check_output_file(file);
  Polygon_soup soup = cli::generate_shape(shape, k);
  cli::write_off(file, soup);
  std::size_t non_quads = 0;
  for (const auto& poly : soup.polygons) non_quads += poly.size() != 4 ? 1 : 0;
  if (non_quads > 0) {  // quad_dominant: valences of a quad mesh do not apply
    std::cout << "wrote " << file << ": " << soup.points.size() << " vertices, " << soup.polygons.size() << " faces ("
              << non_quads << " not quads: partition it with --set refine=linear or refine=catmull_clark)\n";
    return 0;
  }
  Quad_mesh_report r = check_quad_mesh(soup);
  std::cout << "wrote " << file << ": " << r.vertices << " vertices, " << r.faces << " faces, "
            << r.extraordinary_vertices << " extraordinary vertices\n";
  return 0;
}

int run_demo(const std::string& dir) {
  cli::make_directory(dir);
  const std::string mesh = dir + "/sample.off";
  Polygon_soup soup = cli::generate_shape("sample", 0);
  cli::write_off(mesh, soup);
  std::cout << "quadpart demo: bundled sample mesh (a generated L-shaped block with sharp creases) -> " << mesh << "\n";
  int rc = run_check(mesh, false);
  if (rc != 0) return rc;
  rc = run_base_complex(mesh, dir);
  if (rc != 0) return rc;
  // The full path-flipping pipeline (thesis 4.2), then one interpolating bicubic
  // B-spline per patch and the deviation report.
  return cli::run_partition_command(mesh, "pf", {}, true, dir);
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"quadpart: feature-aware partitioning of quadrilateral meshes"};
  app.require_subcommand(1);

  std::string mesh, out, pipeline, shape, file;
  bool json = false, fit = false, ascii = false;
  int k = 0;
  std::vector<std::string> sets;

  auto* check = app.add_subcommand("check", "validate a quad mesh and print its counts");
  check->add_option("MESH", mesh, "OFF, OBJ or PLY file")->required();
  check->add_flag("--json", json, "print one JSON object");

  auto* bc = app.add_subcommand("base-complex", "trace the base complex (thesis 4.3.1) and write it");
  bc->add_option("MESH", mesh, "OFF, OBJ or PLY file")->required();
  bc->add_option("--out", out, "output folder")->required();
  bc->add_flag("--ascii", ascii, "write base_complex.ply as ASCII (default: binary little-endian)");

  auto* gen = app.add_subcommand("generate", "write a generated quad mesh (box, grid, torus, lshape, cross, sample; quad_dominant: with triangles and hexagons)");
  gen->add_option("SHAPE", shape, "shape name")->required();
  gen->add_option("FILE", file, "output file (.obj, .ply, else OFF)")->required();
  gen->add_option("--k", k, "resolution (subdivisions per unit; 0 = the shape's default)");

  auto* demo = app.add_subcommand("demo", "the main job on the bundled sample mesh");
  demo->add_option("--out", out, "output folder")->required();

  auto* part = app.add_subcommand("partition", "partition a quad mesh into patches");
  std::vector<std::string> meshes;
  int jobs = 1;
  part->add_option("MESH", meshes, "OFF, OBJ or PLY file(s); several: one sub-folder each plus summary.csv/.json")
      ->required();
  part->add_option("--jobs", jobs, "meshes partitioned at once (several MESH arguments)")->check(CLI::PositiveNumber);
  part->add_option("--pipeline", pipeline, "mcg, emg, sc, pf, enum or bimonotone")->required();
  // One key=value per --set (repeat --set for more), so that a MESH after it stays a MESH.
  part->add_option("--set", sets, "key=value, one per --set (see the parameter table in the manual)")
      ->allow_extra_args(false);
  part->add_flag("--fit", fit, "fit B-spline surfaces to the patches");
  part->add_flag("--ascii", ascii, "write patches.ply as ASCII (default: binary little-endian)");
  part->add_option("--out", out, "output folder")->required();
  part->footer(cli::parameter_help());

  bool markdown = false;
  auto* params = app.add_subcommand("parameters", "print the parameter keys (--set) with unit, default and range");
  params->add_flag("--markdown", markdown, "as the Markdown table of doc/manual.md");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  try {
    if (*check) return run_check(mesh, json);
    if (*bc) return run_base_complex(mesh, out, ascii);
    if (*gen) return run_generate(shape, file, k);
    if (*demo) return run_demo(out);
    if (*params) {
      std::cout << (markdown ? cli::parameter_markdown() : cli::parameter_help());
      return 0;
    }
    if (*part && meshes.size() == 1) return cli::run_partition_command(meshes[0], pipeline, sets, fit, out, ascii);
    if (*part) return cli::run_collection_command(meshes, pipeline, sets, fit, out, jobs, ascii);
  } catch (const Invalid_input& e) {
    std::cerr << "quadpart: invalid input: " << e.what() << std::endl;
    return 2;
  } catch (const Invalid_parameter& e) {
    std::cerr << "quadpart: " << e.what() << std::endl;
    return 2;
  } catch (const Not_available& e) {
    std::cerr << "quadpart: " << e.what() << std::endl;
    return 2;
  } catch (const cli::Output_location_error& e) {
    std::cerr << "quadpart: unusable output location: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "quadpart: internal error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
