//! \file layout/colour_patches.h
//! A proper colouring of the patch adjacency graph, for pictures: two patches that
//! share an edge of the mesh never get the same colour. DSatur (Brélaz 1979): colour
//! next the patch whose neighbours already use the most distinct colours (ties: more
//! neighbours, then the smaller patch id), with the smallest colour none of its
//! neighbours uses. Deterministic; on the patch layouts of quad meshes it needs 4 to 6
//! colours, so a small palette of saturated colours (`patch_palette_colour`) suffices.
#ifndef QUADPART_LAYOUT_COLOUR_PATCHES_H
#define QUADPART_LAYOUT_COLOUR_PATCHES_H

#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace quadpart {

//! The patch adjacency graph: for each patch id in [0, num_patches), the sorted ids
//! of the patches it shares at least one edge with. Faces with patch `null_index`
//! belong to no patch and are skipped.
//! \pre face_patch has one entry per face, each null_index or in [0, num_patches).
inline std::vector<std::vector<index_t>> patch_adjacency(const Quad_topology& t, const std::vector<index_t>& face_patch,
                                                         index_t num_patches) {
  std::vector<std::pair<index_t, index_t>> pairs;
  for (index_t h = 0; h < 4 * t.num_faces(); ++h) {
    const index_t g = t.face(t.twin(h));
    if (g == null_index) continue;
    const index_t p = face_patch[t.face(h)], q = face_patch[g];
    if (p != q && p != null_index && q != null_index) pairs.emplace_back(p, q);  // both directions: h and its twin
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::vector<index_t>> adjacent(static_cast<std::size_t>(num_patches));
  for (const auto& pq : pairs) adjacent[pq.first].push_back(pq.second);
  return adjacent;
}

//! Colour index (0, 1, ...) of every patch in [0, num_patches) such that patches
//! sharing an edge differ (DSatur, see the file comment). Colour 0 is the most used.
inline std::vector<int> colour_patches(const std::vector<std::vector<index_t>>& adjacent) {
  const index_t n = static_cast<index_t>(adjacent.size());
  std::vector<int> colour(n, -1);
  std::vector<std::vector<int>> neighbour_colours(n);  // sorted, distinct
  // Key: (-saturation, -degree, id); the set's first element is coloured next.
  using Key = std::tuple<int, int, index_t>;
  auto key = [&](index_t p) {
    return Key(-static_cast<int>(neighbour_colours[p].size()), -static_cast<int>(adjacent[p].size()), p);
  };
  std::set<Key> queue;
  for (index_t p = 0; p < n; ++p) queue.insert(key(p));
  while (!queue.empty()) {
    const index_t p = std::get<2>(*queue.begin());
    queue.erase(queue.begin());
    int c = 0;
    for (int used : neighbour_colours[p]) {  // smallest colour not among the neighbours'
      if (used != c) break;
      ++c;
    }
    colour[p] = c;
    for (index_t q : adjacent[p]) {
      if (colour[q] >= 0) continue;
      std::vector<int>& nc = neighbour_colours[q];
      auto it = std::lower_bound(nc.begin(), nc.end(), c);
      if (it != nc.end() && *it == c) continue;
      queue.erase(key(q));
      nc.insert(it, c);
      queue.insert(key(q));
    }
  }
  return colour;
}

//! Colour index of every patch of `face_patch` (ids in [0, num_patches)).
inline std::vector<int> colour_patches(const Quad_topology& t, const std::vector<index_t>& face_patch,
                                       index_t num_patches) {
  return colour_patches(patch_adjacency(t, face_patch, num_patches));
}

//! Number of entries of the saturated palette of `patch_palette_colour`.
constexpr int patch_palette_size = 10;

//! RGB of colour index `c`: ten saturated, mutually distinguishable colours (ordered
//! so that the first four, which most layouts use most, are the most distinct), then
//! golden-ratio steps of hue for the rare colourings that need more.
inline std::array<unsigned char, 3> patch_palette_colour(int c) {
  static const unsigned char palette[patch_palette_size][3] = {
      {230, 40, 50},   // red
      {40, 120, 230},  // blue
      {250, 210, 30},  // yellow
      {40, 180, 70},   // green
      {160, 60, 200},  // purple
      {250, 130, 20},  // orange
      {30, 210, 220},  // cyan
      {240, 70, 190},  // magenta
      {160, 230, 40},  // lime
      {140, 90, 40},   // brown
  };
  if (c >= 0 && c < patch_palette_size) return {palette[c][0], palette[c][1], palette[c][2]};
  const double h = std::fmod(0.137 + 0.618033988749895 * static_cast<double>(c), 1.0) * 6.0;
  const double s = 0.8, v = 0.9;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), u = v * (1 - s * (1 - f));
  double r, g, b;
  switch (i % 6) {
    case 0: r = v; g = u; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = u; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = u; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {static_cast<unsigned char>(r * 255 + 0.5), static_cast<unsigned char>(g * 255 + 0.5),
          static_cast<unsigned char>(b * 255 + 0.5)};
}

} // namespace quadpart

#endif
