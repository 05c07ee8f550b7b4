//! \file bimonotone/quadrivial_region_growing.h
//! The quadrivial region growing (QRG) process (thesis 3.5, Algorithm 1): inside every
//! partition Q of the extended motorcycle graph, bi-monotone regions are grown between the
//! feature curves and the EMG edges, one poly-chord (a run of faces in one grid column)
//! at a time, with the guards LB/UB and the shape control ζ ≤ P_β.
//!
//! For one region: an unconquered face q[i, j] of Q is picked; its poly-chord ch[a, b; j]
//! runs along the column through it up to the boundary of Q, a feature-curve edge or a
//! face already conquered; LB = a, UB = b. The region then grows column by column in +j,
//! and afterwards in −j from the first poly-chord: the general poly-chord ch[a, b; j ± 1]
//! next to the last added ch[a, b; j] is split at its faces that are conquered or have a
//! feature-curve edge towards ch[a, b; j], and between faces separated by a feature-curve
//! edge; its first piece is extended below a when it starts at a = LB, its last piece
//! above b when it ends at b = UB (one face at a time, alternately, while ζ allows it);
//! the longest piece with ζ ≤ P_β is added (ties: the lowest); LB and UB are updated. The
//! direction ends when no piece qualifies. Regions are grown until Q is conquered.
//!
//! Deviations and choices (all documented at their options):
//! - LB/UB: the text (l. 376) widens them (LB = min(LB, c), UB = max(UB, d)); Algorithm 1
//!   (l. 413) narrows them. Widening is the default: it always yields bi-monotone regions
//!   (an extension then enters only rows no poly-chord of the region has entered before),
//!   narrowing does not (test_qrg.cpp shows a counterexample); doc/thesis_readings.md, row "3.5 text".
//! - ζ ≤ P_β (doc/thesis_readings.md, "3.5 shape control"), ζ from the traits' `shape_value`.
//! - The seed face: the thesis picks it at random; the default is the smallest face id of Q
//!   still unconquered, the seeded random choice is an option.
//! - The column direction (the thesis discusses columns "for simplicity"): poly-chords run
//!   across the feature curves of Q, i.e. along i when more feature edges separate
//!   i-neighbours (curves elongated along j) than j-neighbours, along j in the opposite
//!   case; with a tie (or no feature edge) along the longer side of Q (i when a ≥ b).
//!   Forcing a direction is an option.
//!
//! \code
//!   quadpart::Bimonotone_layout qrg = quadpart::grow_quadrivial_regions(m, emg_layout, edge_is_feature);
//! \endcode
#ifndef QUADPART_BIMONOTONE_QUADRIVIAL_REGION_GROWING_H
#define QUADPART_BIMONOTONE_QUADRIVIAL_REGION_GROWING_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/exceptions.h>
#include <quadpart/layout/patch_layout.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {

//! How the guards LB and UB follow the poly-chords added (thesis 3.5).
enum class Qrg_bounds {
  widen,  //!< the text, step 5: LB = min(LB, c), UB = max(UB, d). Always bi-monotone. Default.
  narrow  //!< Algorithm 1: LB = max(LB, c), UB = min(UB, d). May give non-monotone rows.
};

//! Which unconquered face starts the next region.
enum class Qrg_seed_choice {
  smallest_face,  //!< the smallest face id of Q still unconquered (deterministic). Default.
  random          //!< uniformly at random (the thesis), from `Qrg_options::seed`
};

//! The grid direction the poly-chords run along (the thesis' "column direction").
enum class Qrg_chord_direction {
  across_features,  //!< across the feature curves of Q; ties: the longer side. Default.
  longer_side,      //!< along i when a ≥ b, else along j
  along_i,          //!< always along i (the chord's faces share j)
  along_j           //!< always along j
};

//! Parameters of QRG (doc/decisions.md key `shape` = P_β).
struct Qrg_options {
  double shape = 0.2;                                          //!< P_β ≥ 0 (3.5; ζ ≤ P_β)
  Qrg_bounds bounds = Qrg_bounds::widen;                       //!< LB/UB reading
  Qrg_seed_choice seed_choice = Qrg_seed_choice::smallest_face;
  std::uint32_t seed = 1;                                      //!< for `Qrg_seed_choice::random`
  Qrg_chord_direction chord_direction = Qrg_chord_direction::across_features;
};

namespace internal {

//! QRG in one structured patch, on its own (u, w) grid: u along the poly-chords, w across.
template <class Traits>
class Qrg_patch_grower {
public:
  Qrg_patch_grower(const Qrg_options& o, const Traits& traits, std::mt19937& rng) : o_(o), traits_(traits), rng_(rng) {}

  //! Labels every cell with its region, from `next_label` on; returns the next free label.
  //! `free_u[c]`: no barrier between cell c = (u, w) and (u + 1, w); `free_w[c]`: none
  //! between (u, w) and (u, w + 1); `face[c]` the face id (for the seed order).
  index_t grow(index_t nu, index_t nw, const std::vector<index_t>& face, const std::vector<char>& free_u,
               const std::vector<char>& free_w, index_t next_label, std::vector<index_t>& label) {
    nu_ = nu;
    nw_ = nw;
    free_u_ = &free_u;
    free_w_ = &free_w;
    const std::size_t n = std::size_t(nu) * nw;
    label.assign(n, null_index);
    label_ = &label;
    // Seed order: cells by face id (smallest_face), or a pool for the random choice.
    std::vector<std::pair<index_t, std::size_t>> by_face(n);
    for (std::size_t c = 0; c < n; ++c) by_face[c] = {face[c], c};
    std::sort(by_face.begin(), by_face.end());
    std::vector<std::size_t> pool;
    for (const auto& fc : by_face) pool.push_back(fc.second);
    std::size_t cursor = 0;
    for (;;) {
      std::size_t s = n;
      if (o_.seed_choice == Qrg_seed_choice::smallest_face) {
        while (cursor < n && label[pool[cursor]] != null_index) ++cursor;
        if (cursor < n) s = pool[cursor];
      } else {
        while (!pool.empty()) {
          const std::size_t k = rng_() % pool.size();
          if (label[pool[k]] == null_index) {
            s = pool[k];
            break;
          }
          pool[k] = pool.back();
          pool.pop_back();
        }
      }
      if (s == n) break;
      grow_region(static_cast<index_t>(s % std::size_t(nu)), static_cast<index_t>(s / std::size_t(nu)), next_label++);
    }
    return next_label;
  }

private:
  std::size_t at(index_t u, index_t w) const { return std::size_t(w) * nu_ + u; }
  bool is_free(index_t u, index_t w) const { return (*label_)[at(u, w)] == null_index; }
  bool open_u(index_t u, index_t w) const { return (*free_u_)[at(u, w)] != 0; }  // (u,w)|(u+1,w)
  bool open_w(index_t u, index_t w) const { return (*free_w_)[at(u, w)] != 0; }  // (u,w)|(u,w+1)

  void conquer(index_t c, index_t d, index_t w, index_t region) {
    for (index_t u = c; u <= d; ++u) (*label_)[at(u, w)] = region;
  }

  void grow_region(index_t u0, index_t w0, index_t region) {
    // 1. Poly-chord generation.
    index_t a = u0, b = u0;
    while (a > 0 && is_free(a - 1, w0) && open_u(a - 1, w0)) --a;
    while (b + 1 < nu_ && is_free(b + 1, w0) && open_u(b, w0)) ++b;
    conquer(a, b, w0, region);
    index_t LB = a, UB = b;
    // 2. Growing in +w, then in -w from the first poly-chord.
    for (int dir : {+1, -1}) {
      index_t pa = a, pb = b, w = w0;
      for (;;) {
        const index_t wn = w + dir;
        if (wn < 0 || wn >= nw_) break;
        index_t c, d;
        if (!next_chord(pa, pb, w, wn, LB, UB, c, d)) break;
        conquer(c, d, wn, region);
        if (o_.bounds == Qrg_bounds::widen) {
          LB = std::min(LB, c);
          UB = std::max(UB, d);
        } else {
          LB = std::max(LB, c);
          UB = std::min(UB, d);
        }
        pa = c;
        pb = d;
        w = wn;
      }
    }
  }

  //! Steps 1-4 of the procedure of 3.5: ch[c, d; wn] grown from ch[pa, pb; w].
  bool next_chord(index_t pa, index_t pb, index_t w, index_t wn, index_t LB, index_t UB, index_t& c, index_t& d) const {
    // Faces of the general poly-chord that may join: free, no feature edge towards w.
    auto joins = [&](index_t u) { return is_free(u, wn) && open_w(u, std::min(w, wn)); };
    bool found = false;
    index_t best_len = -1;
    const index_t len = pb - pa + 1;
    index_t u = pa;
    while (u <= pb) {
      if (!joins(u)) {
        ++u;
        continue;
      }
      index_t s = u, e = u;
      while (e + 1 <= pb && joins(e + 1) && open_u(e, wn)) ++e;
      u = e + 1;
      // Step 3: extension of the first and the last piece (Algorithm 1: a_0 = a and
      // a_0 = LB; with widened bounds the text's a_0 = LB implies a_0 = a).
      bool down = s == pa && pa == LB, up = e == pb && pb == UB;
      for (bool grew = true; grew;) {
        grew = false;
        if (down && s > 0 && is_free(s - 1, wn) && open_u(s - 1, wn) && extension_allowed(pa, pb, s - 1, e, len)) {
          --s;
          grew = true;
        } else {
          down = false;
        }
        if (up && e + 1 < nu_ && is_free(e + 1, wn) && open_u(e, wn) && extension_allowed(pa, pb, s, e + 1, len)) {
          ++e;
          grew = true;
        } else {
          up = false;
        }
      }
      // Step 4 with shape control: the longest piece with ζ ≤ P_β.
      if (!(traits_.shape_value(pa, pb, s, e) <= o_.shape)) continue;
      if (e - s + 1 > best_len) {
        best_len = e - s + 1;
        c = s;
        d = e;
        found = true;
      }
    }
    return found;
  }

  //! 3.5: "we check the ζ value after each extension and stop extending the poly-chord
  //! once ζ exceeds P_β". A piece shorter than the previous poly-chord may always grow to
  //! its length (ζ then falls).
  bool extension_allowed(index_t pa, index_t pb, index_t s, index_t e, index_t len) const {
    return e - s + 1 <= len || traits_.shape_value(pa, pb, s, e) <= o_.shape;
  }

  const Qrg_options& o_;
  const Traits& traits_;
  std::mt19937& rng_;
  index_t nu_ = 0, nw_ = 0;
  const std::vector<char>* free_u_ = nullptr;
  const std::vector<char>* free_w_ = nullptr;
  std::vector<index_t>* label_ = nullptr;
};

}  // namespace internal

//! QRG (thesis 3.5, Algorithm 1) inside every patch of the EMG layout `emg`, with the
//! edges flagged in `edge_is_feature` (per Quad_topology edge) as barriers. Returns the
//! layout of the regions (`make_bimonotone_layout`, numbered by smallest face), its
//! `edge_is_feature` a copy of the argument. With `Qrg_bounds::widen` every region is
//! bi-monotone and lies inside one patch.
//! \tparam Traits a model of `BimonotoneRegionTraits` (its `shape_value` is used)
//! \throws Invalid_parameter for wrong array sizes or P_β negative or NaN;
//!         Error when a patch of `emg` is not a structured disk (naming its first face; a
//!         bug of the caller: the pipeline's EMG layouts are completed)
template <class Traits = Bimonotone_region_traits>
Bimonotone_layout grow_quadrivial_regions(const Quad_mesh& m, const Patch_layout& emg,
                                          const std::vector<std::uint8_t>& edge_is_feature,
                                          const Qrg_options& o = {}, const Traits& traits = Traits()) {
  static_assert(check_bimonotone_region_traits<Traits>(), "Traits must model BimonotoneRegionTraits");
  const Quad_topology& t = m.topology;
  const index_t nf = t.num_faces();
  if (emg.face_patch.size() != std::size_t(nf) || emg.face_i.size() != std::size_t(nf) ||
      emg.face_j.size() != std::size_t(nf) || emg.face_frame.size() != std::size_t(nf))
    throw Invalid_parameter("grow_quadrivial_regions: the patch layout is not one of this mesh (" +
                            std::to_string(emg.face_patch.size()) + " faces, the mesh has " + std::to_string(nf) + ")");
  if (edge_is_feature.size() != std::size_t(t.num_edges()))
    throw Invalid_parameter("grow_quadrivial_regions: edge_is_feature has " + std::to_string(edge_is_feature.size()) +
                            " entries for " + std::to_string(t.num_edges()) + " edges");
  if (!(o.shape >= 0.0))
    throw Invalid_parameter("shape (P_beta) must be non-negative, got " + std::to_string(o.shape));

  std::mt19937 rng(o.seed);
  internal::Qrg_patch_grower<Traits> grower(o, traits, rng);
  std::vector<index_t> face_label(nf, null_index);
  std::vector<index_t> face, label;
  std::vector<char> free_u, free_w;
  index_t next = 0;
  for (std::size_t p = 0; p < emg.patches.size(); ++p) {
    const Patch& patch = emg.patches[p];
    if (!patch.structured)
      throw Error("grow_quadrivial_regions: patch " + std::to_string(p) + " (face " +
                          std::to_string(patch.faces.empty() ? null_index : patch.faces.front()) +
                          ") is not a structured disk");
    const index_t A = patch.a, B = patch.b;
    // Feature edges inside the patch, by the grid direction of their two faces.
    auto edge_to = [&](index_t f, int side) { return t.edge(4 * f + ((emg.face_frame[f] + side) & 3)); };
    std::size_t sep_i = 0, sep_j = 0;
    for (index_t j = 0; j < B; ++j)
      for (index_t i = 0; i < A; ++i) {
        const index_t f = patch.faces[std::size_t(j) * A + i];
        if (i + 1 < A && edge_is_feature[edge_to(f, 1)]) ++sep_i;
        if (j + 1 < B && edge_is_feature[edge_to(f, 2)]) ++sep_j;
      }
    bool along_i;
    switch (o.chord_direction) {
      case Qrg_chord_direction::along_i: along_i = true; break;
      case Qrg_chord_direction::along_j: along_i = false; break;
      case Qrg_chord_direction::longer_side: along_i = A >= B; break;
      default: along_i = sep_i != sep_j ? sep_i > sep_j : A >= B; break;
    }
    const index_t nu = along_i ? A : B, nw = along_i ? B : A;
    const std::size_t n = std::size_t(nu) * nw;
    face.assign(n, null_index);
    free_u.assign(n, 1);
    free_w.assign(n, 1);
    for (index_t j = 0; j < B; ++j)
      for (index_t i = 0; i < A; ++i) {
        const index_t f = patch.faces[std::size_t(j) * A + i];
        const index_t u = along_i ? i : j, w = along_i ? j : i;
        const std::size_t c = std::size_t(w) * nu + u;
        face[c] = f;
        const bool bi = i + 1 < A && edge_is_feature[edge_to(f, 1)];  // (i,j)|(i+1,j)
        const bool bj = j + 1 < B && edge_is_feature[edge_to(f, 2)];  // (i,j)|(i,j+1)
        free_u[c] = (along_i ? bi : bj) ? 0 : 1;
        free_w[c] = (along_i ? bj : bi) ? 0 : 1;
      }
    next = grower.grow(nu, nw, face, free_u, free_w, next, label);
    for (std::size_t c = 0; c < n; ++c) face_label[face[c]] = label[c];
  }
  return make_bimonotone_layout(m, std::move(face_label), edge_is_feature);
}

}  // namespace quadpart

#endif
