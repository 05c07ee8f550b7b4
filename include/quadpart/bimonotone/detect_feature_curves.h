//! \file bimonotone/detect_feature_curves.h
//! Feature-curve detection in the feature regions (thesis 3.4.2, Fig. 3.6), and
//! `detect_features`, the whole feature detection of thesis 3.4 (regions, then curves).
//!
//! One *run* visits the feature regions in order; a region that is not exhausted yields
//! at most one curve per run:
//! - the allowed edges of R are the edges of its faces that lie inside the partition
//!   (not on the EMG patch boundary), are on no curve yet and are not tagged as feature
//!   neighbours;
//! - the source edge is the allowed edge of maximum unsigned dihedral angle θ (ties:
//!   smaller edge id); when there is none, or it is not a non-flat edge
//!   (‖n_a − n_b‖ ≤ T_Γ), the region is exhausted;
//! - the targets are the vertices of R with the smallest (resp. largest) coordinate
//!   along the elongation. From a source vertex s, a greedy search
//!   (internal/curve_search.h) finds the path of minimum cost f = w + b + d to one target
//!   side; a second search from s, which may not reuse the first path's vertices and
//!   continues its cost (the union is read as one curve through s), finds the path to the
//!   other side. When a target cannot be reached a path ends at the vertex reached
//!   farthest towards it. s is either end of the source edge and either side may come
//!   first: the four unions are compared and the best kept (bi-monotone first when
//!   curves must be, then the longest span along the elongation, then the lowest f);
//! - the union is accepted when it spans more than T_φ grid steps along the elongation
//!   and, unless `Curve_monotonicity::keep`, is bi-monotone (monotone in i and in j).
//!   Otherwise the region is exhausted;
//! - each end is extended straight to the nearest EMG edge (patch boundary) in a
//!   direction that keeps the curve bi-monotone (along the elongation first on ties). The
//!   extension also ends at a vertex of an earlier curve, which already reaches the
//!   partition boundary; it may run over feature-neighbour edges (the tags keep the
//!   *search* away from curves, the extension must reach the boundary);
//! - the curve's edges become feature edges; the edges parallel to each curve edge within
//!   T_ρ grid steps inside the partition are tagged feature neighbours, which no later
//!   search may use.
//! Runs repeat while some region yields a curve (Fig. 3.6 (b)). Each accepted curve turns
//! at least one allowed edge into a feature edge, so there are at most E runs.
#ifndef QUADPART_BIMONOTONE_DETECT_FEATURE_CURVES_H
#define QUADPART_BIMONOTONE_DETECT_FEATURE_CURVES_H

#include <quadpart/bimonotone/detect_feature_regions.h>
#include <quadpart/bimonotone/internal/curve_search.h>
#include <quadpart/geometry/dihedral_angles.h>
#include <quadpart/geometry/face_normals.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace quadpart {

//! A feature curve (thesis 3.4.2): a bi-monotone chain of edges inside one EMG patch
//! (unless `Curve_monotonicity::keep`), from its end with the smaller coordinate along
//! the elongation to the other, both ends on the patch boundary or on an earlier curve.
//! (Not `Feature_curve`: that name is the path-flipping pipeline's curve of thesis 4.2.2.3,
//! structure/extract_feature_curves.h, and both headers meet in the command-line tool.)
struct Bimonotone_feature_curve {
  index_t patch = null_index;
  std::vector<index_t> vertices;  //!< in order, |edges|+1 of them
  std::vector<index_t> edges;     //!< Quad_topology edge ids in order
  index_t region = null_index;    //!< index of the feature region it was found in
  std::size_t run = 0;            //!< the run that found it, from 0
};

//! The result of the feature detection (thesis 3.4).
struct Feature_detection {
  std::vector<Feature_region> regions;
  std::vector<Bimonotone_feature_curve> curves;
  std::vector<std::uint8_t> edge_is_feature;            //!< per edge: on some detected curve
  std::vector<std::uint8_t> edge_is_feature_neighbour;  //!< per edge: tagged by T_ρ (and on no curve)
  std::size_t runs = 0;  //!< runs made, the last of which yielded no curve
};

namespace internal {

class Feature_curve_detector {
public:
  Feature_curve_detector(const Quad_mesh& m, const Patch_layout& emg, const std::vector<double>& nd,
                         const std::vector<double>& theta, const Feature_detection_options& o, Feature_detection& out)
      : t_(m.topology), emg_(emg), nd_(nd), theta_(theta), o_(o), out_(out) {
    out_.edge_is_feature.assign(t_.num_edges(), 0);
    out_.edge_is_feature_neighbour.assign(t_.num_edges(), 0);
    on_curve_.assign(t_.num_vertices(), 0);
    grids_.resize(emg.patches.size());
  }

  void run_all() {
    std::vector<std::uint8_t> exhausted(out_.regions.size(), 0);
    for (std::size_t run = 0;; ++run) {
      if (run > static_cast<std::size_t>(t_.num_edges()))
        throw std::logic_error("detect_features: more runs than edges");  // each run consumes an edge
      bool any = false;
      for (std::size_t r = 0; r < out_.regions.size(); ++r) {
        if (exhausted[r]) continue;
        if (try_region(r, run)) any = true;
        else exhausted[r] = 1;
      }
      out_.runs = run + 1;
      if (!any) break;
    }
  }

private:
  using Point = std::pair<index_t, index_t>;

  const Patch_grid& grid(index_t p) {
    if (grids_[p].p == nullptr) grids_[p] = make_patch_grid(t_, emg_, p);
    return grids_[p];
  }

  bool try_region(std::size_t r, std::size_t run) {
    const Feature_region& R = out_.regions[r];
    const Patch_grid& g = grid(R.patch);
    const bool along_i = R.elongated_along_i;
    // The region's cells in its bounding box.
    index_t ci0 = g.a, ci1 = -1, cj0 = g.b, cj1 = -1;
    cells_.clear();
    for (index_t f : R.faces) {
      const index_t i = emg_.face_i[f], j = emg_.face_j[f];
      cells_.emplace_back(i, j);
      ci0 = std::min(ci0, i); ci1 = std::max(ci1, i);
      cj0 = std::min(cj0, j); cj1 = std::max(cj1, j);
    }
    if (cells_.empty()) return false;
    const index_t bw = ci1 - ci0 + 1, bh = cj1 - cj0 + 1;
    mask_.assign(std::size_t(bw) * bh, 0);
    for (const Point& c : cells_) mask_[std::size_t(c.second - cj0) * bw + (c.first - ci0)] = 1;
    auto in_r = [&](index_t i, index_t j) {
      return i >= ci0 && i <= ci1 && j >= cj0 && j <= cj1 && mask_[std::size_t(j - cj0) * bw + (i - ci0)];
    };
    auto allowed = [&](index_t i, index_t j, int d) -> index_t {  // edge id or null_index
      const index_t ni = i + grid_di[d], nj = j + grid_dj[d];
      if (ni < 0 || nj < 0 || ni > g.a || nj > g.b) return null_index;
      bool incident;
      if (d < 2) { const index_t ei = std::min(i, ni); incident = in_r(ei, j - 1) || in_r(ei, j); }
      else { const index_t ej = std::min(j, nj); incident = in_r(i - 1, ej) || in_r(i, ej); }
      if (!incident) return null_index;
      const index_t e = g.step_edge(i, j, d);
      if (emg_.edge_is_patch_boundary[e] || out_.edge_is_feature[e] || out_.edge_is_feature_neighbour[e]) return null_index;
      return e;
    };
    // Source edge: maximum θ among the allowed edges (each seen from its lower end).
    index_t src = null_index;
    Point s0{0, 0}, s1{0, 0};
    for (index_t j = cj0; j <= cj1 + 1; ++j)
      for (index_t i = ci0; i <= ci1 + 1; ++i)
        for (int d : {0, 2}) {
          const index_t e = allowed(i, j, d);
          if (e == null_index) continue;
          if (src == null_index || theta_[e] > theta_[src] || (theta_[e] == theta_[src] && e < src)) {
            src = e;
            s0 = {i, j};
            s1 = {i + grid_di[d], j + grid_dj[d]};
          }
        }
    if (src == null_index || !(nd_[src] > o_.nonflatness)) return false;

    const index_t lo = along_i ? ci0 : cj0, hi = (along_i ? ci1 : cj1) + 1;
    auto along = [&](const Point& q) { return along_i ? q.first : q.second; };
    auto edge_theta = [&](index_t i, index_t j, int d) {
      const index_t e = allowed(i, j, d);
      return e == null_index ? -1.0 : theta_[e];
    };
    // "One of the vertices" of the source edge, and which target is searched first, are
    // not fixed by the thesis; the second path continues the first one's cost, so the
    // choice matters (a first path can leave s in a direction the second cannot
    // continue bi-monotonically). All four are tried, in the order (s0, s1) × (lower
    // target first, upper first); the best union wins: bi-monotone first (when curves
    // must be), then the longest span along the elongation, then the lowest f(C).
    std::vector<Point> pts;
    Curve_state st;
    bool have = false;
    index_t best_span = 0;
    for (const Point& s : {s0, s1})
      for (int order = 0; order < 2; ++order) {
        Curve_search search(ci0, ci1 + 1, cj0, cj1 + 1);
        const index_t t1 = order == 0 ? lo : hi, t2 = order == 0 ? hi : lo;
        auto first = search.run(s.first, s.second, Curve_state{}, along_i, t1, edge_theta);
        std::vector<Point> cand(first.first.rbegin(), first.first.rend());  // ends at s
        const Curve_state prefix = walk(g, cand);
        for (std::size_t k = 0; k + 1 < cand.size(); ++k) search.block(cand[k].first, cand[k].second);
        auto second = search.run(s.first, s.second, prefix, along_i, t2, edge_theta);
        cand.insert(cand.end(), second.first.begin() + 1, second.first.end());
        if (cand.size() < 2) continue;
        if (along(cand.front()) > along(cand.back())) std::reverse(cand.begin(), cand.end());
        const Curve_state cs = walk(g, cand);
        const index_t span = along(cand.back()) - along(cand.front());
        const bool strict = o_.non_bimonotone_curves == Curve_monotonicity::reject;
        bool better = !have;
        if (have) {
          if (strict && cs.w != st.w) better = cs.w < st.w;
          else if (span != best_span) better = span > best_span;
          else better = cs.cost() < st.cost();
        }
        if (better) { pts = std::move(cand); st = cs; best_span = span; have = true; }
      }
    if (!have || static_cast<std::size_t>(best_span) <= o_.feature_length) return false;
    if (st.w && o_.non_bimonotone_curves == Curve_monotonicity::reject) return false;

    extend(g, pts, st, along_i);
    Bimonotone_feature_curve c;
    c.patch = R.patch;
    c.region = static_cast<index_t>(r);
    c.run = run;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      c.vertices.push_back(g.vertex(pts[k].first, pts[k].second));
      if (k == 0) continue;
      const int d = step_direction(pts[k - 1].first, pts[k - 1].second, pts[k].first, pts[k].second);
      c.edges.push_back(g.step_edge(pts[k - 1].first, pts[k - 1].second, d));
    }
    for (index_t e : c.edges) { out_.edge_is_feature[e] = 1; out_.edge_is_feature_neighbour[e] = 0; }
    for (index_t v : c.vertices) on_curve_[v] = 1;
    tag_neighbours(g, pts);
    out_.curves.push_back(std::move(c));
    return true;
  }

  //! The state of the grid path `pts` read from its first point.
  Curve_state walk(const Patch_grid& g, const std::vector<Point>& pts) const {
    Curve_state st;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const int d = step_direction(pts[k - 1].first, pts[k - 1].second, pts[k].first, pts[k].second);
      st = st.step(d, theta_[g.step_edge(pts[k - 1].first, pts[k - 1].second, d)]);
    }
    return st;
  }

  //! Thesis 3.4.2 post-processing: both ends straight to the nearest EMG edge (or an
  //! earlier curve) without breaking bi-monotonicity; the last end first.
  void extend(const Patch_grid& g, std::vector<Point>& pts, Curve_state& st, bool along_i) {
    auto stops = [&](const Point& q) { return g.on_rim(q.first, q.second) || on_curve_[g.vertex(q.first, q.second)]; };
    auto run_length = [&](Point q, int d) {
      index_t n = 0;
      while (!stops(q)) { q.first += grid_di[d]; q.second += grid_dj[d]; ++n; }
      return n;
    };
    const int fwd = along_i ? 0 : 2, across = along_i ? 2 : 0;
    // Last end: appended steps go outward.
    if (!stops(pts.back())) {
      int best = -1; index_t len = 0;
      for (int d : {fwd, across, across + 1}) {
        if (!st.allows(d)) continue;
        const index_t n = run_length(pts.back(), d);
        if (best < 0 || n < len) { best = d; len = n; }
      }
      for (index_t k = 0; k < len; ++k) {
        Point q{pts.back().first + grid_di[best], pts.back().second + grid_dj[best]};
        st = st.step(best, 0.0);
        pts.push_back(q);
      }
    }
    // First end: prepended steps run inward, opposite to the outward direction d.
    if (!stops(pts.front())) {
      int best = -1; index_t len = 0;
      for (int d : {fwd + 1, across, across + 1}) {
        if (!st.allows(d ^ 1)) continue;
        const index_t n = run_length(pts.front(), d);
        if (best < 0 || n < len) { best = d; len = n; }
      }
      std::vector<Point> head;
      Point q = pts.front();
      for (index_t k = 0; k < len; ++k) { q.first += grid_di[best]; q.second += grid_dj[best]; head.push_back(q); }
      if (len > 0) st = st.step(best ^ 1, 0.0);
      pts.insert(pts.begin(), head.rbegin(), head.rend());
    }
  }

  void tag_neighbours(const Patch_grid& g, const std::vector<Point>& pts) {
    const index_t rho = static_cast<index_t>(std::min<std::size_t>(o_.feature_neighbours, std::size_t(g.a + g.b)));
    auto tag = [&](index_t e) {
      if (!emg_.edge_is_patch_boundary[e] && !out_.edge_is_feature[e]) out_.edge_is_feature_neighbour[e] = 1;
    };
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const index_t i = std::min(pts[k - 1].first, pts[k].first), j = std::min(pts[k - 1].second, pts[k].second);
      const bool i_edge = pts[k - 1].second == pts[k].second;
      for (index_t r = 1; r <= rho; ++r)
        for (index_t sgn : {-1, 1}) {
          if (i_edge) { const index_t nj = j + sgn * r; if (nj >= 0 && nj <= g.b) tag(g.edge_along_i(i, nj)); }
          else { const index_t ni = i + sgn * r; if (ni >= 0 && ni <= g.a) tag(g.edge_along_j(ni, j)); }
        }
    }
  }

  const Quad_topology& t_;
  const Patch_layout& emg_;
  const std::vector<double>& nd_;
  const std::vector<double>& theta_;
  const Feature_detection_options& o_;
  Feature_detection& out_;
  std::vector<std::uint8_t> on_curve_;
  std::vector<Patch_grid> grids_;
  std::vector<Point> cells_;
  std::vector<std::uint8_t> mask_;
};

}  // namespace internal

//! Feature curves (thesis 3.4.2; steps in the file comment) of the given feature regions
//! (from `detect_feature_regions` on the same layout), copied into the result.
//! \param edge_normal_difference ‖n_a − n_b‖ per edge (`edge_normal_differences`)
//! \param theta_deg unsigned dihedral angle per edge, degrees (geometry/dihedral_angles.h)
inline Feature_detection detect_feature_curves(const Quad_mesh& m, const Patch_layout& emg,
                                               const std::vector<Feature_region>& regions,
                                               const std::vector<double>& edge_normal_difference,
                                               const std::vector<double>& theta_deg,
                                               const Feature_detection_options& o = {}) {
  internal::require_feature_inputs(m, emg, "detect_feature_curves", nullptr, {&edge_normal_difference, &theta_deg}, o);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Feature_region& R = regions[r];
    if (R.patch < 0 || R.patch >= static_cast<index_t>(emg.patches.size()))
      throw Invalid_parameter("detect_feature_curves: feature region " + std::to_string(r) + " names patch " +
                              std::to_string(R.patch) + ", not in the layout");
    for (index_t f : R.faces)
      if (f < 0 || f >= m.topology.num_faces() || emg.face_patch[f] != R.patch)
        throw Invalid_parameter("detect_feature_curves: face " + std::to_string(f) + " of feature region " +
                                std::to_string(r) + " is not in its patch " + std::to_string(R.patch));
  }
  Feature_detection out;
  out.regions = regions;
  internal::Feature_curve_detector(m, emg, edge_normal_difference, theta_deg, o, out).run_all();
  return out;
}

//! The feature detection of thesis 3.4: feature regions (3.4.1), then feature curves
//! (3.4.2) in the EMG partitions of `emg`.
//! \param face_nonflatness F_i per face (`face_nonflatness_in_patches`, or
//!        geometry/face_nonflatness.h for N(q) across partition boundaries)
//! \param edge_normal_difference ‖n_a − n_b‖ per edge (`edge_normal_differences`; 0 on boundary edges)
//! \param theta_deg unsigned dihedral angle per edge in degrees (geometry/dihedral_angles.h)
//! \throws Invalid_parameter for arrays of the wrong size or a bad T_Γ;
//!         Error when an EMG patch is not a structured disk (a bug of the caller)
inline Feature_detection detect_features(const Quad_mesh& m, const Patch_layout& emg,
                                         const std::vector<double>& face_nonflatness,
                                         const std::vector<double>& edge_normal_difference,
                                         const std::vector<double>& theta_deg,
                                         const Feature_detection_options& o = {}) {
  return detect_feature_curves(m, emg, detect_feature_regions(m, emg, face_nonflatness, edge_normal_difference, o),
                               edge_normal_difference, theta_deg, o);
}

//! The same from the mesh alone: face normals (doc/decisions.md, diagonals), F_i over N(q) ∩ Q
//! (`face_nonflatness_in_patches`), ‖n_a − n_b‖ and θ.
inline Feature_detection detect_features(const Quad_mesh& m, const Patch_layout& emg,
                                         const Feature_detection_options& o = {}) {
  const std::vector<Vec3> n = face_normals(m);
  return detect_features(m, emg, face_nonflatness_in_patches(m, emg, n), edge_normal_differences(m, n),
                         dihedral_angles(m.topology, n), o);
}

}  // namespace quadpart

#endif
