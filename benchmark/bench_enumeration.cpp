// Motorcycle-graph enumeration (thesis 4.3.1; Table 4.1 reports about 1.2·10^4 graphs
// per second): graphs per second on one core with G_W computed for every graph
// (exhaustive optimum search, no branch-and-bound, not counting mode), counting mode,
// branch-and-bound, and the speed-up on 2 threads.
//
//   bench_enumeration [--threads N]
#include "bench_arguments.h"
#include <quadpart/enumeration/enumerate_motorcycle_graphs.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>

using namespace quadpart;

namespace {

Polygon_soup perturbed(Polygon_soup s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Vec3& p : s.points) p = p + Vec3{u(rng), u(rng), u(rng)};
  return s;
}

void row(const char* name, const Quad_mesh& m, Enumeration_rule rule, unsigned threads) {
  Enumeration_options o;
  o.rule = rule;
  o.branch_and_bound = false;
  o.time_limit_s = 120;
  Motorcycle_graph_enumerator e(m, o);
  const Enumeration_result all = e.optimum();
  const Enumeration_result cnt = e.count();
  o.threads = threads;
  const Enumeration_result par = Motorcycle_graph_enumerator(m, o).optimum();
  o.threads = 1;
  o.branch_and_bound = true;
  const Enumeration_result bnb = Motorcycle_graph_enumerator(m, o).optimum();
  std::printf("%-14s %-3s n %3d graphs %11llu%s | G_W each: %7.3f s %6.2f M/s | count: %6.2f M/s | %u threads: %7.3f s x%.2f %s"
              " | B&B: %7.3f s, %.3g nodes, same optimum %s | G_W %.4f\n",
              name, rule == Enumeration_rule::b4 ? "B4" : "B4'", e.coordinates().size(),
              static_cast<unsigned long long>(all.graphs), all.converged ? "" : "+", all.seconds,
              all.graphs / all.seconds * 1e-6, cnt.graphs / cnt.seconds * 1e-6, threads, par.seconds,
              all.seconds / par.seconds, par.best == all.best && par.graphs == all.graphs ? "(identical)" : "(DIFFERENT)",
              bnb.seconds, double(bnb.nodes), bnb.best == all.best ? "yes" : "NO", all.best_cost);
}

} // namespace

int main(int argc, char** argv) {
  const Bench_arguments args(argc, argv, {"--threads"});
  const unsigned threads = static_cast<unsigned>(args.integer("--threads", 2, 1));
  std::printf("hardware threads: %u\n", std::thread::hardware_concurrency());
  // Two unit boxes: 4096 valid vectors each, 4096^2 = 16.8 million for the pair.
  const Quad_mesh two_boxes = make_quad_mesh(perturbed(make_two_boxes(1), 1));
  row("two boxes", two_boxes, Enumeration_rule::b4_prime, threads);
  // The L of three voxels: 1.6 million (B4') and 4.7 million (B4) vectors.
  const Quad_mesh l = make_quad_mesh(perturbed(make_l_shape(1), 2));
  row("l_shape(1)", l, Enumeration_rule::b4_prime, threads);
  row("l_shape(1)", l, Enumeration_rule::b4, threads);
  return 0;
}
