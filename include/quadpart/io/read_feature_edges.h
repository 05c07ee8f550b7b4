//! \file io/read_feature_edges.h
//! Reads user feature edges (`--set features=FILE`, as QuadWild's `.sharp` files give
//! them): one edge a line as two 0-based vertex indices; blank lines and lines starting
//! with '#' are skipped.
#ifndef QUADPART_IO_READ_FEATURE_EDGES_H
#define QUADPART_IO_READ_FEATURE_EDGES_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace quadpart {

//! \throws Invalid_input naming the file and line for a missing file or a bad line.
inline std::vector<std::pair<index_t, index_t>> read_feature_edges(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))  // opens, then reads nothing: not an empty file
    throw Invalid_input("cannot read feature file '" + path + "': it is a directory");
  std::ifstream in(path);
  if (!in) throw Invalid_input("cannot open feature file '" + path + "'");
  std::vector<std::pair<index_t, index_t>> edges;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first) || first[0] == '#') continue;
    std::istringstream ls2(line);
    long long a = -1, b = -1;
    std::string rest;
    if (!(ls2 >> a >> b) || (ls2 >> rest) || a < 0 || b < 0)
      throw Invalid_input("'" + path + "', line " + std::to_string(n) +
                          ": expected two 0-based vertex indices, got '" + line + "'");
    // Beyond index_t no mesh has the vertex: refused here rather than wrapped around.
    if (a > std::numeric_limits<index_t>::max() || b > std::numeric_limits<index_t>::max())
      throw Invalid_input("'" + path + "', line " + std::to_string(n) + ": vertex index " +
                          std::to_string(std::max(a, b)) + " is out of range (at most " +
                          std::to_string(std::numeric_limits<index_t>::max()) + ")");
    edges.emplace_back(static_cast<index_t>(a), static_cast<index_t>(b));
  }
  return edges;
}

} // namespace quadpart

#endif
