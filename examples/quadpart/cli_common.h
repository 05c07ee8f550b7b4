// Small helpers of the command-line tool: output folders, JSON files, shapes.
#ifndef QUADPART_CLI_COMMON_H
#define QUADPART_CLI_COMMON_H

#include <quadpart/exceptions.h>
#include <quadpart/fitting/deviation.h>
#include <quadpart/fitting/patch_continuity.h>
#include <quadpart/layout/region_layout.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_mesh_report.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace quadpart {
struct Layout_completion;
}

namespace cli {

//! The output location cannot be used (exit 2, doc/command_line.md): `--out` names a
//! file, lies under a file, or is not writable.
class Output_location_error : public quadpart::Error {
public:
  using quadpart::Error::Error;
};

//! Before any work: `dir` is a writable folder, or can be created as one. Throws
//! `Output_location_error` with the reason.
void check_output_folder(const std::string& dir);

//! Before any work: `file` can be written (its folder exists and is writable, it is
//! not a folder). Throws `Output_location_error` with the reason.
void check_output_file(const std::string& file);

//! Creates `dir` (and its parents) and checks that a file can be created in it.
//! Throws `Output_location_error` with the reason.
void make_directory(const std::string& dir);

//! `j` indented by 2; bytes of strings that are not UTF-8 (paths are bytes) become U+FFFD
//! instead of an exception (found by fuzzing: `--set features=` a non-UTF-8 path).
std::string json_text(const nlohmann::ordered_json& j);

//! An indented JSON file (report.json, base_complex.json).
void write_json(const std::string& path, const nlohmann::ordered_json& j);

//! report.json `completion`: the regions layout completion cut, by kind, and what it added.
nlohmann::ordered_json completion_json(const quadpart::Layout_completion& c);

//! report.json `input` (doc/command_line.md), shared by every pipeline.
nlohmann::ordered_json input_json(const quadpart::Quad_mesh_report& input);

//! The deviation keys of report.json `fit`, appended to `fit`: `rms` and `max` of the
//! union of both directions (doc/command_line.md), the bbox diagonal, relative values, each direction.
void add_deviation_json(nlohmann::ordered_json& fit, const quadpart::Deviation_report& d);

//! patch_id.txt: one id per input face, in input order.
void write_patch_ids(const std::string& path, const std::vector<quadpart::index_t>& face_patch);

//! The layout's keys of report.json for either kind of layout (doc/command_line.md), in
//! this order: `patches`, `t_junctions`, `paths`, `global_cost`, `feature_edges` (edges
//! with θ above `feature_angle`, and how many of them lie on region boundaries), `valid`,
//! `checks`, `annuli_split` and `completion` (of `completed`: the layout itself, or for
//! bi-monotone partitions the EMG they start from), `boundary_t_junctions`. Returns the
//! counts of `feature_edges` (total, on boundaries).
std::pair<std::size_t, std::size_t> add_layout_report(nlohmann::ordered_json& report, const quadpart::Patch_layout& L,
                                                      const quadpart::Patch_layout& completed, std::size_t paths,
                                                      double global_cost, const std::vector<double>& theta,
                                                      double feature_angle);

//! report.json's `fit.continuity` (doc/command_line.md): `shared_edges`, `g0_gap`,
//! `g1_angle_deg`, with `whole_sides` for quad patches, `feature` and `smooth` (edges with
//! θ above / at most `feature_angle`).
nlohmann::ordered_json continuity_json(const quadpart::Patch_continuity& c, bool whole_sides);

//! patch_id.txt, patches.ply (binary unless `ascii`), layout.obj and layout.json of
//! either kind of layout into `dir` (doc/command_line.md).
void write_layout_files(const std::string& dir, const quadpart::Quad_mesh& m, const quadpart::Patch_layout& L,
                        bool ascii);

//! Writes OBJ for *.obj, ASCII PLY for *.ply and OFF otherwise.
void write_off(const std::string& path, const quadpart::Polygon_soup& soup);

//! The shapes of `quadpart generate` (k = 0: the shape's default resolution).
quadpart::Polygon_soup generate_shape(const std::string& shape, int k);

} // namespace cli

#endif
