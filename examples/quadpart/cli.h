// The commands of the command-line tool, one translation unit each (doc/command_line.md).
#ifndef QUADPART_CLI_H
#define QUADPART_CLI_H

#include <string>
#include <vector>

namespace cli {

//! `quadpart partition MESH --pipeline NAME ...`: runs the pipeline, writes DIR and
//! returns the exit code (0 valid layout, 1 invalid; errors are thrown).
//! `ascii`: patches.ply in ASCII instead of binary little-endian.
int run_partition_command(const std::string& path, const std::string& pipeline, const std::vector<std::string>& sets,
                          bool fit, const std::string& dir, bool ascii = false);

//! Throws `Invalid_parameter` for an unknown pipeline, key or value, or a key the
//! pipeline does not read.
void validate_partition_arguments(const std::string& pipeline, const std::vector<std::string>& sets, bool fit);

//! `quadpart partition MESH... --jobs N` with several meshes: one sub-folder per mesh
//! and summary.csv / summary.json in `dir`; returns 0 when every mesh succeeded, 1
//! when any internal error (or invalid layout) occurred, 2 otherwise.
int run_collection_command(const std::vector<std::string>& meshes, const std::string& pipeline,
                           const std::vector<std::string>& sets, bool fit, const std::string& dir, int jobs,
                           bool ascii = false);

//! Sub-folder names of a collection: file stems, `name-2`, `name-3`, ... on collisions.
std::vector<std::string> collection_folders(const std::vector<std::string>& meshes);

struct Partition_setup;

//! The keys for `quadpart partition --help` and `quadpart parameters`: one line each, with
//! unit, default (per pipeline where they differ), range and the pipelines that read it.
std::string parameter_help();

//! The manual's parameter table (doc/manual.md, between its marker comments), in Markdown.
std::string parameter_markdown();

//! The bi-monotone pipeline of `quadpart partition` (thesis ch. 3), configured by `setup`.
int run_bimonotone_command(const std::string& path, Partition_setup& setup, const std::string& dir, bool ascii = false);

} // namespace cli

#endif
