//! \file optimisation/trace_with_feature_curves.h
//! SC tracing with feature curves (FC, thesis 4.2.2.3), and which curves are dropped
//! when they do not give a valid layout.
//!
//! Every curve becomes a fixed path and seeds of the tracer (`integrate_feature_curves`),
//! and the whole set is traced once. The thesis expects the result to be a structured
//! partition ("the curves will be automatically included in the paths forming a
//! structured partition", 4.2.2.3); that holds for curves ending at extraordinary
//! vertices or continued by their seeds, but a closed curve, or two curves one quad
//! apart (untagged curves, 4.2.3), can close off a region that is no structured disk:
//! typically an annulus crossed by a single path, whose grid wraps onto itself (olympic,
//! neptune; the annulus split of thesis 3.3 needs two cuts). The thesis is silent on
//! this case. Ours: drop curves until the layout passes `compute_patch_layout`'s checks.
//! Which curves are dropped depends on the rule (`Feature_curve_fallback`); the list is
//! in priority order (the pipeline's: user curves, then extracted ones in the extraction
//! order of 4.2.2.3), and every rule prefers to drop curves late in it:
//!
//! - `one_by_one`, the reference rule (the pipeline's rule before this header): curves
//!   are taken in list order, and a curve is kept when the layout of the curves kept so
//!   far and it is valid. n + 1 tracings for n curves, whatever fails.
//! - `bisection`: bisection over the prefixes of the list (the empty one taken as valid,
//!   the whole one known to fail) finds a valid prefix whose next curve makes it fail;
//!   that curve is dropped and the search goes on, from that prefix, until the whole
//!   shortened list is valid. About 1 + log2 n tracings per dropped curve. Validity is
//!   not monotone in the prefix, so the curve found is not always the first one
//!   `one_by_one` would drop; the two agree whenever validity is monotone.
//! - `localised`, the default: per failing region (a patch that is no structured disk,
//!   or the patches around a vertex failing a vertex check), the last curve in list order
//!   with an edge on the region's faces (on its boundary or inside it) is dropped, all
//!   regions at once, then one re-tracing; a region that still fails (its failure came
//!   from a curve elsewhere changing the tracing around it) loses its next curve in the
//!   next round. Once the layout is valid, the curves dropped before the last round are
//!   re-admitted: all at once when that stays valid (one tracing), else one by one.
//!   Up to `max_localised_rounds` rounds; when a round finds no culprit, or the rounds
//!   run out, the `bisection` result over the whole list is taken instead.
//!   Unlike `one_by_one`, which drops the first curve whose addition fails wherever the
//!   failure shows, this drops the lowest-priority curve next to each failure. On the
//!   real meshes with untagged curves (4.2.3) both drop the same number of curves:
//!   neptune the same curve (6 tracings instead of 154), olympic four curves, three of
//!   them the same (2 tracings instead of 86); both layouts are valid.
//!
//! With every rule: when the first tracing is valid (the common case), that is the only
//! tracing, and no curve is dropped; the result is valid whenever the tracing without
//! any curve is; the kept curves are in input order; everything is deterministic.
#ifndef QUADPART_OPTIMISATION_TRACE_WITH_FEATURE_CURVES_H
#define QUADPART_OPTIMISATION_TRACE_WITH_FEATURE_CURVES_H

#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>
#include <quadpart/optimisation/integrate_feature_curves.h>
#include <quadpart/optimisation/internal/feature_curve_culprits.h>
#include <quadpart/tracing/speed_policies.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace quadpart {

//! Which curves are dropped when the curves do not give a valid layout (see the file comment).
enum class Feature_curve_fallback : std::uint8_t {
  localised,  //!< drop the last curve next to each failing region; bisection if that does not settle it
  bisection,  //!< drop the curve that makes a valid prefix fail, found by bisection; repeat
  one_by_one  //!< the reference: keep each curve, in order, when the layout stays valid
};

//! Options of `trace_with_feature_curves`.
struct Feature_curve_tracing_options {
  Feature_curve_fallback fallback = Feature_curve_fallback::localised;
  //! `localised`: rounds (one re-tracing each) before falling back to `bisection`.
  std::size_t max_localised_rounds = 8;
};

//! Result of `trace_with_feature_curves`.
struct Feature_curve_tracing {
  Motorcycle_graph graph;           //!< traced with the kept curves
  std::vector<Feature_curve> curves; //!< the kept curves, in input order
  std::vector<std::size_t> dropped; //!< input positions of the dropped curves, ascending
  std::size_t tracings = 0;         //!< tracer runs (1 when the first layout is valid)
  std::size_t num_dropped() const { return dropped.size(); }
};

namespace internal {

template <typename SpeedPolicy>
class Feature_curve_tracer {
public:
  Feature_curve_tracer(const Quad_mesh& m, const std::vector<Feature_curve>& curves, const Tracing_options& base,
                       const SpeedPolicy& speed)
      : m_(m), curves_(curves), base_(base), speed_(speed) {}

  //! Traces with the curves at positions `kept` (ascending); sets `valid`.
  Motorcycle_graph trace(const std::vector<std::size_t>& kept, bool& valid) {
    Tracing_options o = base_;
    std::vector<Feature_curve> cs;
    cs.reserve(kept.size());
    for (std::size_t i : kept) cs.push_back(curves_[i]);
    integrate_feature_curves(m_.topology, cs, o);
    Motorcycle_graph g = trace_motorcycle_graph(m_, o, speed_);
    ++tracings;
    layout = compute_patch_layout(m_, g);
    valid = layout.checks.all();
    return g;
  }

  //! Per edge, the position (in `curves_`) of the kept curve on it, or null_index.
  std::vector<index_t> curve_of_edge(const std::vector<std::size_t>& kept) const {
    const Quad_topology& t = m_.topology;
    std::vector<index_t> c(t.num_edges(), null_index);
    for (std::size_t i : kept)
      for (index_t h : curves_[i].halfedges) c[t.edge(h)] = static_cast<index_t>(i);
    return c;
  }

  Patch_layout layout; //!< of the last tracing
  std::size_t tracings = 0;

private:
  const Quad_mesh& m_;
  const std::vector<Feature_curve>& curves_;
  const Tracing_options& base_;
  const SpeedPolicy& speed_;
};

inline std::vector<std::size_t> all_positions(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

//! `bisection`, from a non-empty list `kept` whose layout is known to be invalid.
template <typename SpeedPolicy>
Motorcycle_graph bisect(Feature_curve_tracer<SpeedPolicy>& tr, std::vector<std::size_t>& kept) {
  std::size_t lo = 0; // kept[0, lo) is a valid prefix (the empty one assumed valid)
  bool valid = false;
  Motorcycle_graph g;
  while (!valid && !kept.empty()) {
    std::size_t hi = kept.size(); // kept[0, hi) is invalid
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      bool v = false;
      tr.trace(std::vector<std::size_t>(kept.begin(), kept.begin() + mid), v);
      (v ? lo : hi) = mid;
    }
    kept.erase(kept.begin() + (hi - 1)); // its addition to the valid prefix fails
    lo = hi - 1;
    g = tr.trace(kept, valid);
  }
  return g;
}

//! Sorted union of two ascending position lists.
inline std::vector<std::size_t> merged(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::vector<std::size_t> out(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), out.begin());
  return out;
}

//! `localised`, from the (invalid) tracing of `kept` last run by `tr`. Each round drops
//! the culprit of every failing region (internal/feature_curve_culprits.h) and re-traces.
//! A region that still fails after its culprit went (the failure was not caused by that
//! curve: a curve elsewhere changed the tracing around it) gets the next culprit in the
//! next round; once the layout is valid, the curves dropped in the rounds before the last
//! are re-admitted, all at once if that stays valid, else one by one in list order.
//! Returns false, leaving `kept` and `g` unspecified, when a round finds no culprit or
//! `max_rounds` rounds do not give a valid layout.
template <typename SpeedPolicy>
bool drop_culprits(const Quad_mesh& m, Feature_curve_tracer<SpeedPolicy>& tr, std::vector<std::size_t>& kept,
                   std::size_t max_rounds, Motorcycle_graph& g) {
  std::vector<std::size_t> earlier, last; // dropped before the last round, in the last round
  bool valid = false;
  for (std::size_t round = 0; round < max_rounds && !valid; ++round) {
    const std::vector<index_t> culprits = failing_region_culprits(m.topology, tr.layout, tr.curve_of_edge(kept));
    if (culprits.empty()) return false;
    earlier = merged(earlier, last);
    last.clear();
    std::vector<std::size_t> next;
    for (std::size_t i : kept) {
      if (std::binary_search(culprits.begin(), culprits.end(), static_cast<index_t>(i))) last.push_back(i);
      else next.push_back(i);
    }
    kept = std::move(next);
    g = tr.trace(kept, valid);
  }
  if (!valid) return false;
  if (earlier.empty()) return true;
  bool v = false;
  Motorcycle_graph all = tr.trace(merged(kept, earlier), v);
  if (v) {
    kept = merged(kept, earlier);
    g = std::move(all);
    return true;
  }
  for (std::size_t i : earlier) {
    std::vector<std::size_t> trial = merged(kept, {i});
    Motorcycle_graph h = tr.trace(trial, v);
    if (v) {
      kept = std::move(trial);
      g = std::move(h);
    }
  }
  return true;
}

} // namespace internal

//! Integrates `curves` (thesis 4.2.2.3) into `base` (its seeds, fixed paths and
//! right-hand rule are kept), traces with `speed` and, when the layout fails its checks,
//! drops curves by `options.fallback` until it is valid (see the file comment).
//! \param curves in priority order (the pipeline's: user curves, then extracted ones)
//! \post `result.curves` and `result.dropped` partition `curves`; the layout of
//!       `result.graph` is valid whenever the tracing without any curve is (otherwise it
//!       may fail too: no set of curves was found valid)
template <typename SpeedPolicy = Speed_control>
Feature_curve_tracing trace_with_feature_curves(const Quad_mesh& m, std::vector<Feature_curve> curves,
                                                const Tracing_options& base, const SpeedPolicy& speed,
                                                const Feature_curve_tracing_options& options = {}) {
  Feature_curve_tracing r;
  internal::Feature_curve_tracer<SpeedPolicy> tr(m, curves, base, speed);
  std::vector<std::size_t> kept = internal::all_positions(curves.size());
  bool valid = false;
  if (curves.empty()) {
    // No curve to drop: the plain tracing, unchecked, as the pipeline always did.
    Motorcycle_graph g = trace_motorcycle_graph(m, base, speed);
    r.graph = std::move(g);
    r.tracings = 1;
    return r;
  }
  r.graph = tr.trace(kept, valid);

  if (!valid) {
    switch (options.fallback) {
    case Feature_curve_fallback::one_by_one: {
      std::vector<std::size_t> trial;
      for (std::size_t i = 0; i < curves.size(); ++i) {
        trial.push_back(i);
        bool v = false;
        Motorcycle_graph g = tr.trace(trial, v);
        if (v) r.graph = std::move(g);
        else trial.pop_back();
      }
      // Every curve dropped: the tracing without curves.
      if (trial.empty()) r.graph = tr.trace(trial, valid);
      kept = std::move(trial);
      break;
    }
    case Feature_curve_fallback::bisection:
      r.graph = internal::bisect(tr, kept);
      break;
    case Feature_curve_fallback::localised:
      if (!internal::drop_culprits(m, tr, kept, options.max_localised_rounds, r.graph)) {
        // The whole list is known to be invalid (the first tracing): no need to re-trace it.
        kept = internal::all_positions(curves.size());
        r.graph = internal::bisect(tr, kept);
      }
      break;
    default:
      throw Invalid_parameter("unknown feature-curve fallback");
    }
  }

  std::size_t k = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (k < kept.size() && kept[k] == i) {
      r.curves.push_back(std::move(curves[i]));
      ++k;
    } else {
      r.dropped.push_back(i);
    }
  }
  r.tracings = tr.tracings;
  return r;
}

} // namespace quadpart

#endif
