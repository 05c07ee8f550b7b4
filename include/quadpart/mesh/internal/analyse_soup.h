//! \file mesh/internal/analyse_soup.h
//! One pass over a polygon soup that validates it and, when it is an admissible
//! quad mesh, fills the index-based Quad_topology. Linear time: twins are found
//! through per-vertex lists of outgoing halfedges (valences are small).
#ifndef QUADPART_MESH_INTERNAL_ANALYSE_SOUP_H
#define QUADPART_MESH_INTERNAL_ANALYSE_SOUP_H

#include <quadpart/mesh/is_degenerate_quad.h>
#include <quadpart/mesh/polygon_soup.h>
#include <quadpart/mesh/quad_soup.h>
#include <quadpart/mesh/quad_mesh_report.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <numeric>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

inline std::string edge_name(index_t u, index_t v) {
  return "edge (" + std::to_string(u) + ", " + std::to_string(v) + ")";
}

//! Validates `soup` (a Polygon_soup or a Quad_soup); on success and when `topology` is
//! not null, builds it. Returns the report; `report.valid` tells whether `topology` was built.
//! With `start_at_smallest`, each face's corners are taken from its smallest vertex
//! index on (make_quad_mesh: results independent of where a mesh type starts a face).
//! With `release` (which must be `&soup`, a soup the caller gives up), the faces are
//! freed as soon as the halfedges are built, so that their memory is reused by the
//! arrays that follow instead of fresh pages (which dominate the cost at 10^6 faces).
template <typename Soup>
Quad_mesh_report analyse_polygon_soup(const Soup& soup, Quad_topology* topology, bool start_at_smallest = false,
                                      Soup* release = nullptr) {
  Quad_mesh_report r;
  const index_t nv = static_cast<index_t>(soup.points.size());
  const index_t nf = static_cast<index_t>(num_soup_faces(soup));
  r.vertices = soup.points.size();
  r.faces = num_soup_faces(soup);

  auto fail = [&r](Input_problem p, std::string msg) {
    if (r.problem == Input_problem::none) {
      r.problem = p;
      r.message = std::move(msg);
    }
  };

  if (nf == 0) fail(Input_problem::empty, "empty mesh: no faces");
  for (index_t v = 0; v < nv; ++v)
    if (!is_finite(soup.points[v])) {
      if (r.non_finite_vertices++ == 0)
        fail(Input_problem::non_finite_coordinate,
             "vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
    }

  // Halfedge k of polygon f is offset[f] + k, from corner k to corner k+1.
  std::vector<index_t> offset(nf + 1, 0);
  bool indices_ok = true;
  for (index_t f = 0; f < nf; ++f) {
    const Soup_face poly = soup_face(soup, f);
    offset[f + 1] = offset[f] + static_cast<index_t>(poly.size());
    if (poly.size() != 4) {
      if (r.non_quad_faces++ == 0)
        fail(Input_problem::non_quad_face, "face " + std::to_string(f) + " has " +
                                               std::to_string(poly.size()) +
                                               " vertices, not 4 (the input must be a pure quad mesh)");
    }
    for (std::size_t k = 0; k < poly.size(); ++k) {
      if (poly[k] < 0 || poly[k] >= nv) {
        indices_ok = false;
        fail(Input_problem::bad_vertex_index, "face " + std::to_string(f) + " refers to vertex " +
                                                  std::to_string(poly[k]) + ", but there are only " +
                                                  std::to_string(nv) + " vertices");
      }
      for (std::size_t l = 0; l < k; ++l)
        if (poly[l] == poly[k]) {
          indices_ok = false;
          fail(Input_problem::repeated_vertex,
               "face " + std::to_string(f) + " uses vertex " + std::to_string(poly[k]) + " twice");
        }
    }
    if (poly.size() < 3) indices_ok = false;
  }
  r.pure_quad = (r.non_quad_faces == 0) && nf > 0;
  if (!indices_ok) return r;

  // Degenerate (zero vector area) faces: reported, not an error (doc/decisions.md); found
  // here, on the file's corner order, while the polygons are still there, and put into
  // the report only once the mesh is known to be admissible (below).
  std::vector<index_t> degenerate;
  if (r.pure_quad && r.non_finite_vertices == 0)
    for (index_t f = 0; f < nf; ++f) {
      const Soup_face p = soup_face(soup, f);
      if (is_degenerate_quad(soup.points[p[0]], soup.points[p[1]], soup.points[p[2]], soup.points[p[3]]))
        degenerate.push_back(f);
    }

  // A pure quad soup (every valid input) needs no per-halfedge face and offset arrays:
  // halfedge k of face f is 4 f + k. The general form serves the report on other soups.
  const bool quad = r.non_quad_faces == 0;
  if (quad) std::vector<index_t>().swap(offset);
  const index_t nh = quad ? 4 * nf : offset[nf];
  std::vector<index_t> origin, hface(quad ? 0 : nh);
  bool built = false;
  if constexpr (std::is_same<Soup, Quad_soup>::value) {
    // A flat quad soup the caller gives up is already the origin array once each face
    // starts at its smallest vertex: rotated in place and moved, no copy, no fresh memory.
    if (release) {
      std::vector<index_t>& c = release->corners;
      if (start_at_smallest)
        for (auto q = c.begin(); q != c.end(); q += 4) std::rotate(q, std::min_element(q, q + 4), q + 4);
      origin = std::move(c);
      built = true;
    }
  }
  if (!built) {
    origin.resize(nh);
    for (index_t f = 0; f < nf; ++f) {
      const Soup_face poly = soup_face(soup, f);
      const index_t first = quad ? 4 * f : offset[f];
      const index_t n = static_cast<index_t>(poly.size());
      index_t s0 = 0;
      if (start_at_smallest)
        s0 = static_cast<index_t>(std::min_element(poly.begin(), poly.end()) - poly.begin());
      for (index_t k = 0; k < n; ++k) origin[first + k] = poly[(k + s0) % n];
      if (!quad)
        for (index_t k = 0; k < n; ++k) hface[first + k] = f;
    }
  }
  if (release) release_soup_faces(*release);  // the faces: no use below
  auto face_of = [&](index_t h) { return quad ? h / 4 : hface[h]; };
  auto face_begin = [&](index_t f) { return quad ? 4 * f : offset[f]; };
  auto face_end = [&](index_t f) { return quad ? 4 * f + 4 : offset[f + 1]; };
  auto inext = [&](index_t h) {
    if (quad) return (h & ~index_t(3)) | ((h + 1) & 3);
    return h + 1 < offset[hface[h] + 1] ? h + 1 : offset[hface[h]];
  };
  auto itarget = [&](index_t h) { return origin[inext(h)]; };

  // Outgoing interior halfedges per vertex (CSR). (A parallel array of their targets
  // was measured 3 % slower at 10^6 faces: its 16 MB of fresh pages cost more than the
  // reads of origin it saves.)
  std::vector<index_t> out_begin(nv + 1, 0), out_list(nh);
  for (index_t h = 0; h < nh; ++h) ++out_begin[origin[h] + 1];
  for (index_t v = 0; v < nv; ++v) out_begin[v + 1] += out_begin[v];
  for (index_t h = 0; h < nh; ++h) {
    const index_t i = out_begin[origin[h]]++;  // out_begin[v] runs to the end of v's run ...
    out_list[i] = h;
  }
  for (index_t v = nv; v > 0; --v) out_begin[v] = out_begin[v - 1];  // ... and is moved back
  out_begin[0] = 0;
  for (index_t v = 0; v < nv; ++v)
    if (out_begin[v] == out_begin[v + 1]) ++r.isolated_vertices;

  // Twins; edge-manifoldness; orientation consistency.
  std::vector<index_t> twin(nh, null_index);
  bool edge_manifold = true, oriented = true;
  // same_dir[h]: another halfedge running u->v as well (orientation conflict partner);
  // allocated at the first conflict only.
  std::vector<index_t> same_dir;
  for (index_t h = 0; h < nh; ++h) {
    const index_t u = origin[h], v = itarget(h);
    int n_rev = 0, n_same = 0;
    index_t rev = null_index, same = null_index;
    for (index_t i = out_begin[v]; i < out_begin[v + 1]; ++i)
      if (itarget(out_list[i]) == u) { ++n_rev; rev = out_list[i]; }
    for (index_t i = out_begin[u]; i < out_begin[u + 1]; ++i)
      if (out_list[i] != h && itarget(out_list[i]) == v) { ++n_same; same = out_list[i]; }
    if (1 + n_rev + n_same > 2) {
      if (edge_manifold)
        fail(Input_problem::non_manifold_edge,
             edge_name(std::min(u, v), std::max(u, v)) + " is shared by " +
                 std::to_string(1 + n_rev + n_same) + " faces (non-manifold edge)");
      edge_manifold = false;
    } else if (n_same == 1) {
      if (same_dir.empty()) same_dir.assign(nh, null_index);
      same_dir[h] = same;
      oriented = false;
    } else if (n_rev == 1) {
      twin[h] = rev;
    }
  }
  r.edge_manifold = edge_manifold;
  if (!edge_manifold) return r;

  // Orientability: 2-colour the faces, "flip" parity across same-direction edges.
  // Without a same-direction pair the faces' own orientation is consistent, hence the
  // mesh orientable: the colouring is needed only to tell the two refusals apart.
  r.orientable = true;
  r.consistently_oriented = oriented;
  if (!oriented) {
    std::vector<signed char> flip(nf, -1);
    std::vector<index_t> stack;
    bool orientable = true;
    for (index_t s = 0; s < nf && orientable; ++s) {
      if (flip[s] >= 0) continue;
      flip[s] = 0;
      stack.push_back(s);
      while (!stack.empty() && orientable) {
        index_t f = stack.back();
        stack.pop_back();
        for (index_t h = face_begin(f); h < face_end(f); ++h) {
          index_t g = twin[h] != null_index ? twin[h] : same_dir[h];
          if (g == null_index) continue;
          signed char want = twin[h] != null_index ? flip[f] : static_cast<signed char>(1 - flip[f]);
          index_t fg = face_of(g);
          if (flip[fg] < 0) { flip[fg] = want; stack.push_back(fg); }
          else if (flip[fg] != want) orientable = false;
        }
      }
    }
    r.orientable = orientable;
    {
      index_t h = 0;
      while (same_dir[h] == null_index) ++h;
      index_t u = origin[h], v = itarget(h);
      if (!orientable)
        fail(Input_problem::non_orientable,
             "the mesh is not orientable: faces " + std::to_string(face_of(h)) + " and " +
                 std::to_string(face_of(same_dir[h])) + " run along " + edge_name(u, v) +
                 " in the same direction and no orientation of the faces fixes that");
      else
        fail(Input_problem::inconsistent_orientation,
             "faces " + std::to_string(face_of(h)) + " and " + std::to_string(face_of(same_dir[h])) +
                 " run along " + edge_name(u, v) +
                 " in the same direction (inconsistent orientation; quadpart never reorients input)");
      return r;
    }
  }

  // Boundary halfedges: one per interior halfedge without twin, v->u for u->v.
  std::vector<index_t> b_of;  // boundary index -> its interior twin
  for (index_t h = 0; h < nh; ++h)
    if (twin[h] == null_index) b_of.push_back(h);
  const index_t nb = static_cast<index_t>(b_of.size());
  std::vector<index_t> b_out(nv, null_index);  // boundary halfedge leaving v
  bool vertex_manifold = true;
  for (index_t b = 0; b < nb; ++b) {
    index_t v = itarget(b_of[b]);  // boundary halfedge runs v -> origin
    if (b_out[v] != null_index) {
      if (vertex_manifold)
        fail(Input_problem::non_manifold_vertex,
             "vertex " + std::to_string(v) + " lies on the boundary more than once (non-manifold vertex)");
      vertex_manifold = false;
    } else {
      b_out[v] = b;
    }
  }
  if (!vertex_manifold) { r.vertex_manifold = false; return r; }

  // Full halfedge arrays (interior then boundary).
  const index_t H = nh + nb;
  std::vector<index_t> bnext(nb), bprev(nb);
  origin.resize(H);
  twin.resize(H);
  for (index_t b = 0; b < nb; ++b) {
    index_t h = b_of[b];
    origin[nh + b] = itarget(h);
    twin[nh + b] = h;
    twin[h] = nh + b;
  }
  for (index_t b = 0; b < nb; ++b) {
    index_t to = origin[b_of[b]];  // target of boundary halfedge b
    index_t nb_next = b_out[to];
    bnext[b] = nh + nb_next;
    bprev[nb_next] = nh + b;
  }
  auto anext = [&](index_t h) { return h < nh ? inext(h) : bnext[h - nh]; };
  auto aprev = [&](index_t h) {
    if (h >= nh) return bprev[h - nh];
    return h == face_begin(face_of(h)) ? face_end(face_of(h)) - 1 : h - 1;
  };

  // Vertex-manifoldness: one fan of outgoing halfedges around each vertex.
  std::vector<index_t> vout(nv, null_index);
  std::vector<int> valence(nv, 0);
  for (index_t v = 0; v < nv; ++v) {
    index_t count = out_begin[v + 1] - out_begin[v];
    if (count == 0) continue;
    index_t start = b_out[v] != null_index ? nh + b_out[v] : out_list[out_begin[v]];
    int orbit = 0;
    index_t o = start;
    do {
      ++orbit;
      o = twin[aprev(o)];
    } while (o != start && orbit <= count + 1);
    int expected = count + (b_out[v] != null_index ? 1 : 0);
    if (orbit != expected) {
      if (vertex_manifold)
        fail(Input_problem::non_manifold_vertex,
             "vertex " + std::to_string(v) + " joins " + "faces that form more than one fan (non-manifold vertex)");
      vertex_manifold = false;
    }
    vout[v] = start;
    valence[v] = expected;
  }
  r.vertex_manifold = vertex_manifold;
  if (!vertex_manifold) return r;

  // Edges, in order of their smallest halfedge.
  std::vector<index_t> edge_of(H, null_index), edge_he;
  edge_he.reserve(static_cast<std::size_t>(nb) + static_cast<std::size_t>(nh - nb) / 2);
  for (index_t h = 0; h < H; ++h)
    if (edge_of[h] == null_index) {
      edge_of[h] = edge_of[twin[h]] = static_cast<index_t>(edge_he.size());
      edge_he.push_back(h);
    }
  r.edges = edge_he.size();
  r.boundary_edges = static_cast<std::size_t>(nb);

  // Boundary loops.
  {
    std::vector<char> seen(nb, 0);
    for (index_t b = 0; b < nb; ++b) {
      if (seen[b]) continue;
      ++r.boundary_loops;
      index_t c = b;
      while (!seen[c]) { seen[c] = 1; c = bnext[c] - nh; }
    }
  }

  // Components (union-find over faces across interior edges).
  std::vector<index_t> comp(nf);
  std::iota(comp.begin(), comp.end(), 0);
  auto find = [&comp](index_t a) {
    while (comp[a] != a) { comp[a] = comp[comp[a]]; a = comp[a]; }
    return a;
  };
  for (index_t h = 0; h < nh; ++h)
    if (twin[h] < nh) {  // an interior twin (boundary halfedges come after nh)
      index_t a = find(face_of(h)), b = find(face_of(twin[h]));
      if (a != b) { if (a < b) comp[b] = a; else comp[a] = b; }
    }
  std::vector<index_t> comp_id(nf, null_index);
  index_t ncomp = 0;
  std::vector<index_t> root_id(nf, null_index);
  for (index_t f = 0; f < nf; ++f) {
    index_t root = find(f);
    if (root_id[root] == null_index) root_id[root] = ncomp++;
    comp_id[f] = root_id[root];
  }
  r.components = static_cast<std::size_t>(ncomp);

  // Valences, extraordinary vertices, per-component Euler data.
  std::vector<long> comp_chi(ncomp, 0), comp_loops(ncomp, 0);
  std::vector<char> comp_has_ev(ncomp, 0), comp_has_boundary(ncomp, 0);
  for (index_t v = 0; v < nv; ++v) {
    if (vout[v] == null_index) continue;
    index_t some = out_list[out_begin[v]];
    index_t c = comp_id[face_of(some)];
    comp_chi[c] += 1;
    bool bnd = b_out[v] != null_index;
    int d = valence[v];
    if (bnd) {
      comp_has_boundary[c] = 1;
      ++r.boundary_valence_histogram[d];
      if (d != 2 && d != 3) { ++r.boundary_extraordinary_vertices; comp_has_ev[c] = 1; }
    } else {
      ++r.interior_valence_histogram[d];
      if (d != 4) { ++r.extraordinary_valence_histogram[d]; ++r.extraordinary_vertices; comp_has_ev[c] = 1; }
    }
  }
  r.extraordinary_vertices += r.boundary_extraordinary_vertices;
  for (index_t e = 0; e < static_cast<index_t>(edge_he.size()); ++e) {
    index_t h = edge_he[e];
    comp_chi[comp_id[face_of(h < nh ? h : twin[h])]] -= 1;
  }
  for (index_t f = 0; f < nf; ++f) comp_chi[comp_id[f]] += 1;
  {
    std::vector<char> seen(nb, 0);
    for (index_t b = 0; b < nb; ++b) {
      if (seen[b]) continue;
      comp_loops[comp_id[face_of(b_of[b])]] += 1;
      index_t c = b;
      while (!seen[c]) { seen[c] = 1; c = bnext[c] - nh; }
    }
  }
  r.euler_characteristic = 0;
  r.genus = 0;
  for (index_t c = 0; c < ncomp; ++c) {
    r.euler_characteristic += comp_chi[c];
    r.genus += (2 - comp_chi[c] - comp_loops[c]) / 2;
    if (!comp_has_ev[c] && !comp_has_boundary[c]) ++r.structured_tori;
  }

  r.degenerate_faces = degenerate.size();
  r.degenerate_face_list = std::move(degenerate);

  r.valid = (r.problem == Input_problem::none);
  if (!r.valid || topology == nullptr) return r;

  // Build the Quad_topology.
  using A = Quad_topology_access;
  Quad_topology& t = *topology;
  A::set_sizes(t, nv, nf, ncomp);
  A::origin(t) = std::move(origin);
  A::twin(t) = std::move(twin);
  A::edge_of(t) = std::move(edge_of);
  A::bnext(t) = std::move(bnext);
  A::bprev(t) = std::move(bprev);
  A::edge_halfedge(t) = std::move(edge_he);
  A::vertex_out(t) = std::move(vout);
  A::valence(t) = std::move(valence);
  A::face_component(t) = std::move(comp_id);

  std::vector<index_t>& straight = A::straight(t);
  straight.assign(H, null_index);
  for (index_t v = 0; v < nv; ++v) {
    if (t.is_isolated(v)) continue;
    index_t o0 = t.vertex_halfedge(v);
    if (!t.is_boundary_vertex(v) && t.valence(v) == 4) {
      index_t r4[4];
      r4[0] = o0;
      for (int k = 1; k < 4; ++k) r4[k] = t.rotate_ccw(r4[k - 1]);
      for (int k = 0; k < 4; ++k) straight[t.twin(r4[k])] = r4[(k + 2) & 3];
    } else if (t.is_boundary_vertex(v) && t.valence(v) == 3) {
      // o0 is the boundary halfedge leaving v; rotate_ccw(o0) is the interior halfedge
      // of the other boundary edge at v (see the file comment of quad_topology.h).
      index_t o1 = t.rotate_ccw(o0);
      straight[t.twin(o0)] = o1;
      straight[t.twin(o1)] = o0;
    }
  }
  return r;
}

} // namespace internal
} // namespace quadpart

#endif
