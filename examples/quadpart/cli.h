// The commands of the command-line tool, one translation unit each (doc/command_line.md).
#ifndef QUADPART_CLI_H
#define QUADPART_CLI_H

#include <quadpart/parameter_table.h>

#include <string>
#include <vector>

namespace cli {

//! `quadpart partition MESH --pipeline NAME ...`: runs the pipeline, writes DIR and
//! returns the exit code (0 valid layout, 1 invalid; errors are thrown).
int run_partition_command(const std::string& path, const std::string& pipeline, const std::vector<std::string>& sets,
                          bool fit, const std::string& dir);

//! The bi-monotone pipeline of `quadpart partition` (thesis ch. 3).
int run_bimonotone_command(const std::string& path, const quadpart::Parameter_values& params, bool fit,
                           const std::string& dir);

} // namespace cli

#endif
