// Archetype test of the concept `QuadFaceGraph` (doc/concepts/QuadFaceGraph.md): a mesh
// type that provides exactly what the page lists, and nothing else (no MutableFaceGraph
// functions, no `source`, no iterator typedefs, no index maps), is enough for the
// FaceGraph overloads of quadpart. The run checks that the results equal those of the
// same calls on a CGAL::Surface_mesh holding the same generated mesh.
#include <quadpart/mesh/check_quad_mesh.h>
#include <quadpart/mesh/face_graph_soup.h>
#include <quadpart/mesh/generators.h>
#include <quadpart/mesh/make_quad_mesh.h>
#include <quadpart/partition_bimonotone.h>
#include <quadpart/tracing/trace_motorcycle_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/property_map.hpp>
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mesh_archetype {

using quadpart::index_t;
using quadpart::null_index;

// Descriptors: copyable, default-constructible to a null value distinct from every valid
// descriptor (CGAL's halfedges_around_face compares with `halfedge_descriptor()`),
// equality comparable; no ordering.
template <int Tag>
struct Descriptor {
  index_t i = null_index;
  Descriptor() = default;
  explicit Descriptor(index_t j) : i(j) {}
  friend bool operator==(Descriptor a, Descriptor b) { return a.i == b.i; }
  friend bool operator!=(Descriptor a, Descriptor b) { return a.i != b.i; }
};
using Vertex = Descriptor<0>;
using Halfedge = Descriptor<1>;
using Edge = Descriptor<2>;
using Face = Descriptor<3>;

// The point: coordinates 0..2 by operator[], convertible by CGAL::to_double.
class Point {
public:
  Point(double x, double y, double z) : c_{x, y, z} {}
  double operator[](int k) const { return c_[k]; }

private:
  double c_[3];
};

// A quad mesh built from a valid soup by its own constructor (the concept asks for no
// way to build one). Halfedge 4f + k runs from corner k to corner k + 1 of face f, with
// the corners in soup order; boundary halfedges follow.
class Mesh {
public:
  explicit Mesh(const quadpart::Polygon_soup& soup) {
    for (const quadpart::Vec3& p : soup.points) points_.emplace_back(p.x, p.y, p.z);
    const index_t nf = static_cast<index_t>(soup.polygons.size());
    std::map<std::pair<index_t, index_t>, index_t> directed;
    for (index_t f = 0; f < nf; ++f)
      for (int k = 0; k < 4; ++k) {
        const index_t h = 4 * f + k;
        target_.push_back(soup.polygons[f][(k + 1) % 4]);
        directed[{soup.polygons[f][k], soup.polygons[f][(k + 1) % 4]}] = h;
      }
    opposite_.assign(4 * nf, null_index);
    for (index_t f = 0; f < nf; ++f)
      for (int k = 0; k < 4; ++k) {
        const index_t h = 4 * f + k, u = soup.polygons[f][k], v = soup.polygons[f][(k + 1) % 4];
        auto it = directed.find({v, u});
        if (it != directed.end()) {
          opposite_[h] = it->second;
        } else {  // a boundary halfedge, from v to u
          opposite_[h] = static_cast<index_t>(target_.size());
          opposite_.push_back(h);
          target_.push_back(u);
        }
      }
    num_faces_ = nf;
  }

  index_t num_points() const { return static_cast<index_t>(points_.size()); }
  index_t num_faces() const { return num_faces_; }
  const Point& point(index_t v) const { return points_[v]; }
  index_t target(index_t h) const { return target_[h]; }
  index_t opposite(index_t h) const { return opposite_[h]; }
  index_t next(index_t h) const { return (h & ~index_t(3)) | ((h + 1) & 3); }  // face halfedges only
  index_t prev(index_t h) const { return (h & ~index_t(3)) | ((h + 3) & 3); }

private:
  std::vector<Point> points_;
  std::vector<index_t> target_, opposite_;
  index_t num_faces_ = 0;
};

// The readable vertex point map, `get(map, v)`.
struct Point_map {
  const Mesh* mesh;
  friend const Point& get(const Point_map& m, Vertex v) { return m.mesh->point(v.i); }
};

} // namespace mesh_archetype

// std::hash of vertex descriptors (face_graph_to_soup numbers the vertices) and of
// halfedge descriptors (the tracing overload's extra seeds); not of edges and faces.
namespace std {
template <>
struct hash<mesh_archetype::Vertex> {
  std::size_t operator()(const mesh_archetype::Vertex& d) const { return std::hash<quadpart::index_t>()(d.i); }
};
template <>
struct hash<mesh_archetype::Halfedge> {
  std::size_t operator()(const mesh_archetype::Halfedge& d) const { return std::hash<quadpart::index_t>()(d.i); }
};
} // namespace std

namespace boost {
template <>
struct graph_traits<mesh_archetype::Mesh> {
  using vertex_descriptor = mesh_archetype::Vertex;
  using halfedge_descriptor = mesh_archetype::Halfedge;
  using edge_descriptor = mesh_archetype::Edge;
  using face_descriptor = mesh_archetype::Face;
};
template <>
struct property_map<mesh_archetype::Mesh, CGAL::vertex_point_t> {
  using type = mesh_archetype::Point_map;
  using const_type = mesh_archetype::Point_map;
};
} // namespace boost

namespace CGAL {
template <>
struct graph_has_property<mesh_archetype::Mesh, boost::vertex_point_t> : CGAL::Tag_true {};
} // namespace CGAL

namespace mesh_archetype {

// The free functions of the page, found by argument-dependent lookup.
inline std::vector<Vertex> vertices(const Mesh& g) {
  std::vector<Vertex> r;
  for (index_t v = 0; v < g.num_points(); ++v) r.emplace_back(v);
  return r;
}
inline std::size_t num_vertices(const Mesh& g) { return g.num_points(); }
inline std::vector<Face> faces(const Mesh& g) {
  std::vector<Face> r;
  for (index_t f = 0; f < g.num_faces(); ++f) r.emplace_back(f);
  return r;
}
inline Halfedge halfedge(Face f, const Mesh&) { return Halfedge(4 * f.i); }
inline Halfedge next(Halfedge h, const Mesh& g) { return Halfedge(g.next(h.i)); }
inline Halfedge prev(Halfedge h, const Mesh& g) { return Halfedge(g.prev(h.i)); }
inline Halfedge opposite(Halfedge h, const Mesh& g) { return Halfedge(g.opposite(h.i)); }
inline Vertex target(Halfedge h, const Mesh& g) { return Vertex(g.target(h.i)); }
inline Edge edge(Halfedge h, const Mesh& g) { return Edge(std::min(h.i, g.opposite(h.i))); }
inline Point_map get(CGAL::vertex_point_t, const Mesh& g) { return Point_map{&g}; }

} // namespace mesh_archetype

namespace {

using namespace quadpart;
using Surface_mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

// Result maps of the test (not part of the concept): `put` into a std::map.
struct Index_less {
  template <typename D>
  bool operator()(const D& a, const D& b) const { return a.i < b.i; }
};
template <typename Key>
using Less = std::conditional_t<std::is_same<Key, Surface_mesh::Edge_index>::value ||
                                    std::is_same<Key, Surface_mesh::Face_index>::value,
                                std::less<Key>, Index_less>;
template <typename Key, typename Value>
using Values = std::map<Key, Value, Less<Key>>;
template <typename Key, typename Value>
struct Put_map {
  using key_type = Key;
  using value_type = Value;
  using reference = Value;
  using category = boost::writable_property_map_tag;
  Values<Key, Value>* values;
  friend void put(const Put_map& m, const Key& k, const Value& v) { (*m.values)[k] = v; }
};

// A per-edge result keyed by the edge's two vertex indices (smaller first) and a
// per-face result by face index: the same keys for both mesh types.
template <typename FaceGraph, typename Map>
std::map<std::pair<index_t, index_t>, bool> by_vertex_pair(const FaceGraph& g, const Map& values) {
  const auto im = make_quad_mesh(g);
  const Quad_topology& t = im.mesh.topology;
  std::map<std::pair<index_t, index_t>, bool> r;
  for (index_t e = 0; e < t.num_edges(); ++e) {
    const index_t h = t.edge_halfedge(e);
    r[std::minmax(t.origin(h), t.target(h))] = values.at(im.edge(e, g));
  }
  return r;
}
template <typename FaceGraph, typename Map>
std::vector<std::size_t> by_face_index(const FaceGraph& g, const Map& values) {
  std::vector<std::size_t> r;
  for (auto f : faces(g)) r.push_back(values.at(f));
  return r;
}

template <typename FaceGraph>
struct Facegraph_results {
  std::size_t paths = 0, partitions = 0;
  std::map<std::pair<index_t, index_t>, bool> on_graph, partition_boundary;
  std::vector<std::size_t> partition;
};

template <typename FaceGraph>
Facegraph_results<FaceGraph> run_overloads(const FaceGraph& g) {
  using Traits = boost::graph_traits<FaceGraph>;
  Facegraph_results<FaceGraph> r;
  Values<typename Traits::edge_descriptor, bool> on_graph, boundary;
  Values<typename Traits::face_descriptor, std::size_t> partition;
  r.paths = trace_motorcycle_graph(g, Put_map<typename Traits::edge_descriptor, bool>{&on_graph});
  r.partitions = partition_bimonotone(g, Put_map<typename Traits::face_descriptor, std::size_t>{&partition},
                                      Put_map<typename Traits::edge_descriptor, bool>{&boundary});
  r.on_graph = by_vertex_pair(g, on_graph);
  r.partition_boundary = by_vertex_pair(g, boundary);
  r.partition = by_face_index(g, partition);
  return r;
}

void check_same_results(const Polygon_soup& soup) {
  const mesh_archetype::Mesh a(soup);
  Surface_mesh s;
  soup_to_face_graph(soup, s);

  // check_quad_mesh / require_quad_mesh: the same report.
  const Quad_mesh_report ra = check_quad_mesh(a), rs = check_quad_mesh(s);
  BOOST_TEST(ra.valid);
  BOOST_TEST(ra.faces == soup.polygons.size());
  BOOST_TEST(ra.boundary_edges == rs.boundary_edges);
  BOOST_TEST(ra.faces == rs.faces);
  BOOST_TEST(ra.edges == rs.edges);
  BOOST_TEST(ra.genus == rs.genus);
  BOOST_TEST(ra.boundary_loops == rs.boundary_loops);
  BOOST_TEST(ra.extraordinary_vertices == rs.extraordinary_vertices);
  BOOST_TEST(ra.interior_valence_histogram == rs.interior_valence_histogram);
  BOOST_CHECK_NO_THROW(require_quad_mesh(a));

  // make_quad_mesh: the same topology and points, and every topology halfedge maps back
  // to an archetype halfedge with the same target.
  const auto ia = make_quad_mesh(a);
  const auto is = make_quad_mesh(s);
  const Quad_topology& ta = ia.mesh.topology;
  const Quad_topology& ts = is.mesh.topology;
  BOOST_TEST(ta.num_halfedges() == ts.num_halfedges());
  BOOST_TEST(ta.num_edges() == ts.num_edges());
  bool same = ta.num_halfedges() == ts.num_halfedges() && ia.halfedges.size() == static_cast<std::size_t>(ta.num_halfedges());
  for (index_t h = 0; same && h < ta.num_halfedges(); ++h)
    same = ta.origin(h) == ts.origin(h) && ta.twin(h) == ts.twin(h) && ta.straight(h) == ts.straight(h) &&
           target(ia.halfedges[h], a).i == ta.target(h);
  BOOST_TEST(same);
  BOOST_TEST(ia.mesh.points == is.mesh.points);

  // The tracing overload (Eppstein's motorcycle graph, 2.2.1) and the bi-monotone
  // pipeline (ch. 3) write the same values through the caller's property maps.
  const auto xa = run_overloads(a);
  const auto xs = run_overloads(s);
  BOOST_TEST(xa.paths > 0u);
  BOOST_TEST(xa.paths == xs.paths);
  BOOST_TEST(xa.on_graph.size() == ta.num_edges());
  BOOST_TEST(xa.on_graph == xs.on_graph);
  BOOST_TEST(xa.partitions > 1u);
  BOOST_TEST(xa.partitions == xs.partitions);
  BOOST_TEST(xa.partition.size() == soup.polygons.size());
  BOOST_TEST(xa.partition == xs.partition);
  BOOST_TEST(xa.partition_boundary == xs.partition_boundary);
}

} // namespace

BOOST_AUTO_TEST_SUITE(concepts)

BOOST_AUTO_TEST_CASE(quad_face_graph_archetype_l_shape) { check_same_results(make_l_shape(1)); }

BOOST_AUTO_TEST_CASE(quad_face_graph_archetype_box_and_open_l_shape) {
  check_same_results(make_subdivided_box(3));
  // With a boundary (border halfedges from `opposite`): the L-shaped block without its
  // first face.
  Polygon_soup open = make_l_shape(1);
  open.polygons.erase(open.polygons.begin());
  check_same_results(open);
}

BOOST_AUTO_TEST_CASE(quad_face_graph_archetype_reports_invalid_input) {
  // The archetype is read like any FaceGraph, so its content is validated: a NaN
  // coordinate is reported naming the vertex, as for the soup itself, and refused.
  Polygon_soup soup = make_subdivided_box(2);
  soup.points[3].x = std::numeric_limits<double>::quiet_NaN();
  const mesh_archetype::Mesh a(soup);
  const Quad_mesh_report r = check_quad_mesh(a);
  BOOST_TEST(!r.valid);
  BOOST_TEST(static_cast<int>(r.problem) == static_cast<int>(Input_problem::non_finite_coordinate));
  BOOST_TEST(r.message == check_quad_mesh(soup).message);
  BOOST_TEST(r.message.find("vertex 3") != std::string::npos, r.message);
  BOOST_CHECK_THROW(make_quad_mesh(a), Invalid_input);
}

BOOST_AUTO_TEST_SUITE_END()
