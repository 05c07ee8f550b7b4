// The input of `quadpart partition`: read, refined when `--set refine=...` asks for it
// (mesh/refine_polygon_soup.h), validated (doc/command_line.md, "Quad-dominant input").
#ifndef QUADPART_CLI_INPUT_MESH_H
#define QUADPART_CLI_INPUT_MESH_H

#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/refine_polygon_soup.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace cli {

struct Input_mesh {
  quadpart::Quad_mesh mesh;             //!< what the pipeline runs on (refined when asked)
  quadpart::Quad_mesh_report report;    //!< of `mesh`
  quadpart::Refinement refinement = quadpart::Refinement::none;
  quadpart::Polygon_soup refined;       //!< the refined soup (refinement != none)
  std::vector<quadpart::index_t> input_face;  //!< per refined face, its face in the file
  std::size_t file_vertices = 0, file_faces = 0, file_non_quads = 0;
  double read_ms = 0, refine_ms = 0;
};

//! Reads `path`, refuses a mostly non-quad mesh (pointing to a quad remesher) and, with
//! refine=none, a non-quad face (naming the option); refines otherwise; validates.
//! \throws quadpart::Invalid_input naming the file's element
Input_mesh read_input_mesh(const std::string& path, quadpart::Refinement refine);

//! refined.obj and refined_faces.txt in `dir` when the input was refined.
void write_refinement(const std::string& dir, const Input_mesh& in);

//! report.json `refine` (null when not refined).
nlohmann::ordered_json refinement_json(const Input_mesh& in);

} // namespace cli

#endif
