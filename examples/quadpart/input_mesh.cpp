// The input of `quadpart partition`: read, refined when asked, validated.
#include "input_mesh.h"

#include <quadpart/exceptions.h>
#include <quadpart/io/internal/atomic_file.h>
#include <quadpart/io/read_polygon_soup.h>
#include <quadpart/io/write_polygon_soup.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

namespace cli {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

Input_mesh read_input_mesh(const std::string& path, quadpart::Refinement refine) {
  using namespace quadpart;
  Input_mesh in;
  in.refinement = refine;
  const std::string mode = refine == Refinement::linear ? "linear" : "catmull_clark";  // named only when refining
  auto t0 = std::chrono::steady_clock::now();
  // Without refinement the reader refuses the first non-quad face at once, naming its line
  // and the option; only then is the file read again as polygons, to tell a triangle mesh
  // (point to a quad remesher) from a quad-dominant one (keep the reader's message).
  if (in.refinement == Refinement::none) {
    // The pure-quad input is read flat (mesh/quad_soup.h): at 10^6 faces this saves a
    // million small allocations and about 40 MB of fresh memory.
    Quad_soup quads;
    try {
      // Two threads where the machine has them: the same soup, read sooner.
      quads = read_quad_soup(path, std::thread::hardware_concurrency() >= 2 ? 2 : 1);
    } catch (const Invalid_input& first) {
      if (std::string(first.what()).find("vertices, not 4") == std::string::npos) throw;
      std::string triangle_mesh;  // the refusal pointing to a quad remesher, if it is one
      try {
        Read_options polygons;
        polygons.allow_polygons = true;
        Polygon_soup all = read_polygon_soup(path, polygons);
        if (count_non_quad_faces(all) > 0) require_quad_dominant(all);
      } catch (const Invalid_input& e) {
        // Either a triangle mesh, or the file fails further on (a lying face degree):
        // then the first refusal stands.
        if (std::string(e.what()).find("remesher") != std::string::npos) triangle_mesh = e.what();
      }
      if (!triangle_mesh.empty()) throw Invalid_input("'" + path + "': " + triangle_mesh);
      throw;
    }
    in.read_ms = ms_since(t0);
    in.file_vertices = quads.points.size();
    in.file_faces = quads.num_faces();
    in.file_non_quads = 0;
    in.mesh = make_quad_mesh(std::move(quads), &in.report);
    return in;
  }
  Read_options polygons;
  polygons.allow_polygons = true;
  Polygon_soup soup = read_polygon_soup(path, polygons);
  in.read_ms = ms_since(t0);
  in.file_vertices = soup.points.size();
  in.file_faces = soup.polygons.size();
  in.file_non_quads = count_non_quad_faces(soup);
  auto named = [&](const std::string& why) { return "'" + path + "': " + why; };

  if (in.file_non_quads > 0) {
    try {
      require_quad_dominant(soup);
    } catch (const Invalid_input& e) {
      throw Invalid_input(named(e.what()));
    }
  }
  t0 = std::chrono::steady_clock::now();
  Refined_polygon_soup r;
  try {
    r = refine_polygon_soup(soup, in.refinement);
  } catch (const Invalid_input& e) {
    throw Invalid_input(named(e.what()));
  }
  in.refine_ms = ms_since(t0);
  in.refined = r.soup;
  in.input_face = std::move(r.input_face);
  try {
    in.mesh = make_quad_mesh(std::move(r.soup), &in.report);
  } catch (const Invalid_input& e) {
    // Refined faces and new vertices are named in the file's terms where possible.
    std::string why = e.what();
    if (why.rfind("face ", 0) == 0) {
      const long f = std::strtol(why.c_str() + 5, nullptr, 10);
      if (f >= 0 && static_cast<std::size_t>(f) < in.input_face.size())
        why += " (refined face " + std::to_string(f) + " lies in face " + std::to_string(in.input_face[f]) +
               " of the file)";
    }
    throw Invalid_input(named("after refine=" + mode + ": " + why));
  }
  return in;
}

void write_refinement(const std::string& dir, const Input_mesh& in) {
  if (in.refinement == quadpart::Refinement::none) return;
  quadpart::write_obj(dir + "/refined.obj", in.refined);
  quadpart::internal::write_file_atomically(dir + "/refined_faces.txt", [&](std::ostream& out) {
    for (quadpart::index_t f : in.input_face) out << f << '\n';
  });
}

nlohmann::ordered_json refinement_json(const Input_mesh& in) {
  if (in.refinement == quadpart::Refinement::none) return nullptr;
  return {{"method", in.refinement == quadpart::Refinement::linear ? "linear" : "catmull_clark"},
          {"file_vertices", in.file_vertices},
          {"file_faces", in.file_faces},
          {"file_non_quad_faces", in.file_non_quads},
          {"refined_vertices", in.refined.points.size()},
          {"refined_faces", in.refined.polygons.size()},
          {"ms", in.refine_ms}};
}

} // namespace cli
