// A visitor (concept MotorcycleTracksVisitor, doc/concepts/MotorcycleTracksVisitor.md)
// reports progress during motorcycle-graph enumeration (thesis 4.3.1) and stops it
// early; the best graph seen so far is kept.   example_enumeration_visitor
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <cstdint>
#include <iostream>
#include <limits>
#include <vector>

// Copyable (visitors are taken by value): the results live behind a pointer.
struct Progress_and_stop {
  struct Seen {
    std::uint64_t graphs = 0;
    double best = std::numeric_limits<double>::infinity();
    std::vector<quadpart::index_t> best_x;
  };
  Seen* seen;
  std::uint64_t stop_after;
  bool tracks(const std::vector<quadpart::index_t>& x, double global_cost) {
    ++seen->graphs;
    if (global_cost < seen->best) seen->best = global_cost, seen->best_x = x;
    if (seen->graphs % 250000 == 0) std::cout << "  " << seen->graphs << " graphs, best G_W " << seen->best << "\n";
    return seen->graphs < stop_after;  // false stops the search
  }
};

int main() {
  using namespace quadpart;
  const Quad_mesh mesh = make_quad_mesh(make_l_shape(0));
  Motorcycle_graph_enumerator e(mesh);
  std::cout << e.coordinates().size() << " separatrices\n";

  Progress_and_stop::Seen all;
  const Enumeration_result full = e.enumerate(Progress_and_stop{&all, std::numeric_limits<std::uint64_t>::max()});
  Progress_and_stop::Seen some;
  const Enumeration_result stopped = e.enumerate(Progress_and_stop{&some, all.graphs / 2 + 1});
  std::cout << "full search: " << full.graphs << " valid graphs, best G_W " << all.best << "\n"
            << "stopped after " << some.graphs << " graphs (converged: " << std::boolalpha << stopped.converged
            << "), best G_W so far " << some.best << "\n";
  if (all.graphs < 2 || stopped.converged || some.graphs != all.graphs / 2 + 1 || some.best < all.best) return 1;
  const Motorcycle_graph g = e.graph(some.best_x);
  std::cout << "its motorcycle graph: " << g.num_paths() << " paths, "
            << (compute_patch_layout(mesh, g).checks.all() ? "valid" : "INVALID") << " layout\n";
  return compute_patch_layout(mesh, g).checks.all() ? 0 : 1;
}
