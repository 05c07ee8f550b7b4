// FNV-1a fingerprints of pipeline results, to compare outputs bit for bit (same
// layout, same graph, same costs) without storing them.
#ifndef QUADPART_TEST_COMMON_FINGERPRINT_H
#define QUADPART_TEST_COMMON_FINGERPRINT_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/tracing/motorcycle_graph.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace quadpart_test {

class Fingerprint {
public:
  void add(const void* data, std::size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void add(const std::vector<T>& v) {
    add_value(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) add(v.data(), v.size() * sizeof(T));
  }
  template <typename T>
  void add_value(const T& x) { add(&x, sizeof x); }
  void add(const quadpart::Motorcycle_graph& g) {
    add_value(static_cast<std::uint64_t>(g.paths.size()));
    for (const quadpart::Motorcycle_path& p : g.paths) {
      add_value(static_cast<int>(p.kind));
      add_value(p.seed_vertex), add_value(p.seed_halfedge), add_value(p.parent);
      add(p.vertices), add(p.halfedges);
      add_value(static_cast<int>(p.end)), add_value(p.blocking_path), add_value(p.mid_edge_halfedge);
    }
    add(g.edge_on_graph), add(g.edge_path);
  }
  //! The values each kind of layout was fingerprinted with before the two became one
  //! type (so that the recorded fingerprints still hold).
  void add(const quadpart::Patch_layout& L) {
    add(L.face_patch), add(L.edge_is_patch_boundary);
    if (L.kind == quadpart::Layout_kind::quad_patches) {
      add(L.face_i), add(L.face_j);
      return;
    }
    add(L.edge_is_feature);
    for (const quadpart::Patch& p : L.patches) add_value(p.planar);
  }
  std::uint64_t value() const { return h_; }

private:
  std::uint64_t h_ = 14695981039346656037ull;
};

} // namespace quadpart_test

#endif
