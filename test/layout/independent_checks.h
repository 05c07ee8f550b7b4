// Checks of patch layouts that do not use the layout code: a patch is a structured
// a x b disk when, cut along its boundary, it is a disk (one boundary loop, Euler
// characteristic 1) whose interior vertices all have valence 4 and whose boundary has
// exactly four corners (one patch face) and no reflex vertex (three or more patch
// faces), with opposite sides of equal length and a * b faces (Eppstein et al.).
#ifndef QUADPART_TEST_LAYOUT_INDEPENDENT_CHECKS_H
#define QUADPART_TEST_LAYOUT_INDEPENDENT_CHECKS_H

#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace quadpart_test {

using quadpart::index_t;

struct Disk_shape {
  bool ok = false;
  std::string why;
  index_t a = 0, b = 0;
};

//! The shape of the patch made of `faces`, cut along the edges flagged in `cut`.
inline Disk_shape independent_disk_shape(const quadpart::Quad_topology& t, const std::vector<index_t>& faces,
                                         const std::vector<std::uint8_t>& cut) {
  Disk_shape r;
  std::set<index_t> in(faces.begin(), faces.end());
  std::set<index_t> boundary_vertices;
  std::vector<index_t> bh;
  for (index_t f : faces)
    for (int k = 0; k < 4; ++k) {
      index_t h = 4 * f + k;
      index_t g = t.face(t.twin(h));
      if (!cut[t.edge(h)] && (g == quadpart::null_index || !in.count(g))) {
        r.why = "face " + std::to_string(f) + " has an uncut edge to another patch";
        return r;
      }
      if (cut[t.edge(h)]) { bh.push_back(h); boundary_vertices.insert(t.origin(h)); }
    }
  // Walk the boundary loops; at each boundary vertex count the patch faces of its wedge.
  std::set<index_t> done;
  int loops = 0;
  std::vector<int> wedge_sizes; // along the (single) loop, in order
  for (index_t s : bh) {
    if (done.count(s)) continue;
    ++loops;
    for (index_t h = s; !done.count(h);) {
      done.insert(h);
      int wedge = 1;
      index_t g = t.next(h);
      while (!cut[t.edge(g)]) { g = t.next(t.twin(g)); ++wedge; }
      wedge_sizes.push_back(wedge);
      h = g;
    }
  }
  std::set<index_t> interior;
  for (index_t f : faces)
    for (int k = 0; k < 4; ++k)
      if (!boundary_vertices.count(t.face_vertex(f, k))) interior.insert(t.face_vertex(f, k));
  long F = static_cast<long>(faces.size()), B = static_cast<long>(bh.size());
  long chi = static_cast<long>(interior.size()) + B - (2 * F + B / 2) + F;
  if (loops != 1 || chi != 1) { r.why = "not a disk: " + std::to_string(loops) + " loops, chi " + std::to_string(chi); return r; }
  for (index_t v : interior)
    if (t.is_boundary_vertex(v) || t.valence(v) != 4) { r.why = "interior vertex " + std::to_string(v) + " not regular"; return r; }
  std::vector<int> side;
  int corners = 0;
  // Rotate the loop to start at a corner, then measure the sides between corners.
  auto first = std::find(wedge_sizes.begin(), wedge_sizes.end(), 1);
  if (first == wedge_sizes.end()) { r.why = "no corner"; return r; }
  std::rotate(wedge_sizes.begin(), first, wedge_sizes.end());
  int len = 0;
  for (std::size_t k = 0; k < wedge_sizes.size(); ++k) {
    ++len; // the boundary edge after this wedge's vertex... counted from the corner on
    int w = wedge_sizes[(k + 1) % wedge_sizes.size()];
    if (w >= 3) { r.why = "reflex boundary vertex"; return r; }
    if (w == 1) { ++corners; side.push_back(len); len = 0; }
  }
  if (corners != 4) { r.why = std::to_string(corners) + " corners"; return r; }
  if (side[0] != side[2] || side[1] != side[3]) { r.why = "opposite sides differ"; return r; }
  if (static_cast<long>(side[0]) * side[1] != F) { r.why = "a*b != F"; return r; }
  r.ok = true;
  r.a = side[0];
  r.b = side[1];
  return r;
}

//! Canonical form of a face partition: patch ids renumbered by first appearance.
inline std::vector<index_t> canonical_partition(const std::vector<index_t>& face_patch) {
  std::map<index_t, index_t> rename;
  std::vector<index_t> out;
  for (index_t p : face_patch) {
    auto it = rename.emplace(p, static_cast<index_t>(rename.size())).first;
    out.push_back(it->second);
  }
  return out;
}

} // namespace quadpart_test

#endif
