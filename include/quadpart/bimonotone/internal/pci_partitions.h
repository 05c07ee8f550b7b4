//! \file bimonotone/internal/pci_partitions.h
//! Machinery of `improve_partition_configuration` (thesis 3.6): the partitions being
//! improved, shared by the planar merge (internal/pci_planar_merge.h, 3.6.1), the growth
//! (internal/pci_growth.h, 3.6.3) and the absorption after it. Each face has its partition
//! and its cell (i, j, frame) in the grid of that partition; partition ids are never
//! reused (a merged or re-split partition is a new id, the old one is no longer `alive`).
#ifndef QUADPART_BIMONOTONE_INTERNAL_PCI_PARTITIONS_H
#define QUADPART_BIMONOTONE_INTERNAL_PCI_PARTITIONS_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/partition_configuration_options.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>
#include <quadpart/mesh/vec3.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace quadpart {
namespace internal {

//! The partitions of PCI and the inputs every step reads.
template <class Traits>
struct Pci_partitions {
  struct Part {
    std::vector<index_t> faces;  // exact except for a neighbour while R grows (see part)
    bool alive = true, processed = false;
    double energy = 0;
    index_t min_face = 0;
  };

  Pci_partitions(const Quad_mesh& m, const Bimonotone_layout& input, const std::vector<double>& nonflatness,
                 const std::vector<Vec3>& normals, const Partition_configuration_options& options,
                 const Traits& region_traits)
      : t(m.topology), in(input), F(nonflatness), n(normals), o(options), traits(region_traits), checker(m.topology) {}

  // --- input ---------------------------------------------------------------------------
  void load() {
    const index_t nf = t.num_faces();
    part.assign(nf, null_index);
    fi.assign(nf, 0);
    fj.assign(nf, 0);
    fk.assign(nf, 0);
    if (in.face_i.size() != std::size_t(nf) || in.face_j.size() != std::size_t(nf) ||
        in.face_frame.size() != std::size_t(nf))
      throw Invalid_input("improve_partition_configuration: the layout's grid arrays do not have one entry per face");
    for (std::size_t p = 0; p < in.patches.size(); ++p) {
      const Bimonotone_partition& bp = in.patches[p];
      if (bp.faces.empty())
        throw Invalid_input("improve_partition_configuration: partition " + std::to_string(p) + " has no face");
      Part q;
      for (std::size_t k = 0; k < bp.faces.size(); ++k) {
        const index_t f = bp.faces[k];
        if (f < 0 || f >= nf || part[f] != null_index)
          throw Invalid_input("improve_partition_configuration: face " + std::to_string(f) + " of partition " +
                              std::to_string(p) + " is not a face of the mesh or lies in two partitions");
        if (in.face_i[f] == null_index || in.face_j[f] == null_index)
          throw Invalid_input("improve_partition_configuration: partition " + std::to_string(p) + " (face " +
                              std::to_string(f) + ") has no grid: it is not a bi-monotone region");
        part[f] = static_cast<index_t>(p);
        fi[f] = in.face_i[f];
        fj[f] = in.face_j[f];
        fk[f] = in.face_frame[f];
        q.faces.push_back(f);
      }
      parts.push_back(std::move(q));
    }
    for (index_t f = 0; f < nf; ++f)
      if (part[f] == null_index)
        throw Invalid_input("improve_partition_configuration: face " + std::to_string(f) + " is in no partition");
    for (Part& q : parts) finish(q);
  }

  void finish(Part& q) {
    std::sort(q.faces.begin(), q.faces.end());
    q.min_face = q.faces.front();
    index_t imin = fi[q.min_face], imax = imin, jmin = fj[q.min_face], jmax = jmin;
    double sum = 0;
    for (index_t f : q.faces) {
      imin = std::min(imin, fi[f]); imax = std::max(imax, fi[f]);
      jmin = std::min(jmin, fj[f]); jmax = std::max(jmax, fj[f]);
      sum += F[f];
    }
    const std::size_t w = std::size_t(imax - imin + 1), h = std::size_t(jmax - jmin + 1);
    q.energy = traits.partition_energy(sum / double(q.faces.size()), std::max(w, h), std::min(w, h), q.faces.size());
  }

  index_t new_part(std::vector<index_t> faces) {
    Part q;
    q.faces = std::move(faces);
    const index_t id = static_cast<index_t>(parts.size());
    for (index_t f : q.faces) part[f] = id;
    finish(q);
    parts.push_back(std::move(q));
    return id;
  }

  //! Adopts the development of the faces last checked by `checker` as their grid.
  void adopt_development(const std::vector<index_t>& faces) {
    for (index_t f : faces) {
      fi[f] = checker.face_i(f);
      fj[f] = checker.face_j(f);
      fk[f] = static_cast<std::uint8_t>(checker.face_frame(f));
    }
  }

  bool is_feature(index_t h) const { return in.edge_is_feature[t.edge(h)] != 0; }

  //! Successive line lengths all satisfy ζ ≤ P_β, read in one direction or the other.
  bool lines_ok(const std::vector<index_t>& len) const {
    for (std::size_t k = 1; k < len.size(); ++k) {
      const index_t p = len[k - 1], q = len[k];
      if (!(traits.shape_value(0, p - 1, 0, q - 1) <= o.shape) && !(traits.shape_value(0, q - 1, 0, p - 1) <= o.shape))
        return false;
    }
    return true;
  }

  //! The shape control of a union just checked (bi-monotone) by `checker`: its rows, or
  //! its columns, in order, satisfy ζ ≤ P_β between successive lengths (`lines_ok`).
  bool union_shape_ok(const std::vector<index_t>& u) {
    row_n_.assign(std::size_t(checker.height()), 0);
    col_n_.assign(std::size_t(checker.width()), 0);
    for (index_t f : u) {
      ++row_n_[std::size_t(checker.face_j(f))];
      ++col_n_[std::size_t(checker.face_i(f))];
    }
    return lines_ok(row_n_) || lines_ok(col_n_);
  }

  const Quad_topology& t;
  const Bimonotone_layout& in;    //!< the input layout (its `edge_is_feature`)
  const std::vector<double>& F;   //!< non-flatness F_i per face
  const std::vector<Vec3>& n;     //!< unit normal per face
  const Partition_configuration_options& o;
  const Traits& traits;
  Bimonotone_region_checker checker;
  std::vector<Part> parts;
  std::vector<index_t> part, fi, fj;  //!< per face: its partition and its cell in that partition's grid
  std::vector<std::uint8_t> fk;       //!< per face: its frame in that grid

private:
  std::vector<index_t> row_n_, col_n_;
};

}  // namespace internal
}  // namespace quadpart

#endif
