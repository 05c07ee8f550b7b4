//! \file bimonotone/improve_partition_configuration.h
//! The partition configuration improvement (PCI) process (thesis 3.6.1 and 3.6.3,
//! Algorithm 2, read after its prose as doc/thesis_readings.md says): planar partitions are detected
//! and merged, then the partitions are grown, lowest energy E = F·A/N first, one
//! poly-chord at a time in their four directions, across partition boundaries (EMG
//! boundaries included) up to the feature curves, taking faces from their neighbours.
//! Options: bimonotone/partition_configuration_options.h. Implementation: the planar merge and
//! the absorption in internal/pci_planar_merge.h, the growth in internal/pci_growth.h.
//!
//! 3.6.1, planar merge: a partition is planar when all its face normals differ from the
//! normal of a reference face by less than T_Γ0 (traits `is_planar`; the thesis picks the
//! face at random, the default traits take the smallest face). Two neighbouring planar
//! partitions whose normals (traits `partition_normal`) differ by less than T_Γ0 are
//! merged, in the order of their ids, until no pair merges, but only when no feature edge
//! separates them and their union is a bi-monotone region (`Bimonotone_region_checker`)
//! that is planar itself and, by default, meets the shape control (see below); otherwise
//! the pair stays apart (the thesis does not say what happens to a union that is not
//! bi-monotone: keeping both partitions keeps every check).
//!
//! 3.6.3, partition growing: the unprocessed partition R of lowest energy (traits
//! `partition_energy`; ties: smallest face) is grown. R's grid develops into Z² across the
//! partition boundaries. For each side s_k of R not processed yet, the side poly-chord ch_k
//! is R's outermost row (or column) there, one segment [a, b] since R is bi-monotone; the
//! general neighbour poly-chord nch_k is the line of faces across it, split where a face is
//! across a feature-curve edge, at the mesh boundary, processed, already in R or would make
//! R's development inconsistent, and between two faces that are not glued along their
//! common edge or are separated by a feature edge (at an extraordinary vertex on the seam
//! the faces across do not glue: this is the split of "mesh regularity", and it keeps every
//! extraordinary vertex out of R's inside). A piece starting at a = LB (R's lowest index
//! along the side) is extended below a, one that ends at b = UB above b (the LB/UB rule of
//! 3.5, which keeps R bi-monotone), while ζ allows it; the longest piece with ζ ≤ P_β is
//! nch_k. A side without such a piece is set processed. Of the remaining sides the one whose
//! nch_k has the lowest un-flatness S_k (mean F of its faces; ties: side order −j, +i, +j,
//! −i) is grown by nch_k, whose faces leave their partitions. When all four sides are
//! processed, R and its faces are processed and never change again. Each neighbour that
//! lost faces is split into bi-monotone partitions: its remaining faces into
//! edge-connected components, each kept whole when it is bi-monotone (and, by default,
//! respects P_β, see `Pci_neighbour_split`), otherwise cut by QRG (3.5) on its own grid.
//! The energies of the new partitions are computed and the next R is the lowest again
//! ("sort G by energy E").
//!
//! Shape control of a union (`Pci_merge_shape::shape_control`): 3.6.3 lists the constraints
//! "the PCI process takes into account" (bi-monotonicity, mesh regularity, and shape control
//! "as with the QRG process", where ζ ≤ P_β holds between successive poly-chords). A merged
//! region is read as grown poly-chord by poly-chord: its rows, or its columns, taken in
//! order, have successive lengths with ζ ≤ P_β (each pair read in one direction or the
//! other, as `Pci_neighbour_split::shape_control`). With P_β = 0 a union must have equal
//! rows or equal columns; the larger P_β, the more unions qualify and the fewer partitions
//! remain (3.7: smaller P_β gives more quad-like partitions, "but their number increases").
//!
//! Absorption (`Pci_absorption::whole_neighbours`, after the growing): two neighbouring
//! partitions are merged when no feature-curve (or screened) edge lies between them and
//! their union is a bi-monotone region (`Bimonotone_region_checker`: one grid, no slit, no
//! extraordinary vertex inside) that meets the shape control. Pairs are taken smallest
//! first (by the smaller, then the larger face count, then ids), until no pair merges.
//!
//! Deviations and choices:
//! - The shape control on the planar merge (default; a reading): 3.6.1 alone says two
//!   planar neighbours "are merged". Without it (`Pci_merge_shape::bimonotone_only`, the
//!   earlier behaviour) P_β barely changes the count on CAD-like meshes, whose partitions
//!   are mostly bounded by feature curves and merged by the P_β-independent planar merge
//!   (issue 7: fandisk_pmp 24/24/24/25 partitions at P_β = 0/0.2/0.4/0.6; with it and
//!   the absorption 33/30/26/23).
//! - Absorption (default; `Pci_absorption::off` is the thesis): 3.6.3 sets a grown
//!   partition "processed" and never changes it again, so a neighbour grown later (or a
//!   remnant a grown partition has shrunk to a few faces) cannot grow into it even when
//!   the two would make one admissible partition; the thesis' Fig. 3.8 shows such
//!   neighbours "disappear". Absorption completes that: it merges pairs whose union meets
//!   the constraints 3.6.3 names for a grown partition (bi-monotone, no extraordinary
//!   vertex and no feature-curve edge inside, shape control), so P_β decides how far it
//!   goes. When it ends, no two neighbours with such a union remain.
//! - By default (`Pci_neighbour_policy::keep_whole`) a poly-chord is added only when each
//!   neighbour it takes faces from loses all of them or keeps one partition that needs no
//!   split; otherwise the side is processed, as at a feature curve. The number of
//!   partitions then never rises; with the thesis' policy (`split`) it does on some inputs
//!   (a box without feature edges: 6 EMG patches become 10 partitions at P_β = 0.2,
//!   test_pci.cpp), which goes against the aim of 3.6 ("large partitions").
//! - R's own bi-monotonicity is never violated: an extension enters only rows (columns) R
//!   has not entered (LB/UB), so the thesis' "split its last-added poly-chord" never has to
//!   happen; faces that would break it are not added.
//! - Neighbours are split after R is complete, not after each poly-chord: R's growth does
//!   not depend on how the unprocessed faces are grouped, so the result is the same.
//! - Termination: every step adds faces to R or closes a side; the number of steps is
//!   bounded by 6·#faces + 16 and exceeding it throws `Error` (it cannot happen).
//!
//! \code
//!   quadpart::Bimonotone_layout pci =
//!       quadpart::improve_partition_configuration(m, qrg, face_nonflatness, face_normals);
//! \endcode
#ifndef QUADPART_BIMONOTONE_IMPROVE_PARTITION_CONFIGURATION_H
#define QUADPART_BIMONOTONE_IMPROVE_PARTITION_CONFIGURATION_H

#include <quadpart/layout/region_layout.h>
#include <quadpart/bimonotone/bimonotone_region_traits.h>
#include <quadpart/bimonotone/internal/pci_growth.h>
#include <quadpart/bimonotone/internal/pci_partitions.h>
#include <quadpart/bimonotone/internal/pci_planar_merge.h>
#include <quadpart/bimonotone/make_bimonotone_layout.h>
#include <quadpart/bimonotone/partition_configuration_options.h>
#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <cmath>
#include <string>
#include <vector>

namespace quadpart {

//! PCI (thesis 3.6.1, 3.6.3; see the file comment) on the layout `qrg` (QRG's partitions
//! after the screening of 3.6.2): `qrg.edge_is_feature` holds the feature-curve edges,
//! which no partition may contain. Returns the improved layout (`make_bimonotone_layout`,
//! partitions numbered by their smallest face, the same `edge_is_feature`), with
//! `Bimonotone_partition::planar` set by the traits' `is_planar` with T_Γ0. When
//! `qrg.checks.all()` holds, so does the result's; the number of partitions usually falls.
//! \param face_nonflatness F_i per face (traits `face_nonflatness`)
//! \param face_normals unit normal per face (traits `face_normals`; zero where undefined)
//! \tparam Traits a model of `BimonotoneRegionTraits`
//! \throws Invalid_parameter for arrays of the wrong size or P_β, T_Γ0 negative or NaN;
//!         Invalid_input when a partition of `qrg` has no grid (not a bi-monotone region)
//!         or a face is in no partition
template <class Traits = Bimonotone_region_traits>
Bimonotone_layout improve_partition_configuration(const Quad_mesh& m, const Bimonotone_layout& qrg,
                                                  const std::vector<double>& face_nonflatness,
                                                  const std::vector<Vec3>& face_normals,
                                                  const Partition_configuration_options& o = {},
                                                  const Traits& traits = Traits()) {
  static_assert(check_bimonotone_region_traits<Traits>(), "Traits must model BimonotoneRegionTraits");
  const Quad_topology& t = m.topology;
  const std::size_t nf = std::size_t(t.num_faces()), ne = std::size_t(t.num_edges());
  if (qrg.face_patch.size() != nf)
    throw Invalid_parameter("improve_partition_configuration: the layout has " +
                            std::to_string(qrg.face_patch.size()) + " faces, the mesh " + std::to_string(nf));
  if (qrg.edge_is_feature.size() != ne)
    throw Invalid_parameter("improve_partition_configuration: edge_is_feature has " +
                            std::to_string(qrg.edge_is_feature.size()) + " entries for " + std::to_string(ne) + " edges");
  if (face_nonflatness.size() != nf || face_normals.size() != nf)
    throw Invalid_parameter("improve_partition_configuration: face_nonflatness and face_normals need " +
                            std::to_string(nf) + " entries, got " + std::to_string(face_nonflatness.size()) + " and " +
                            std::to_string(face_normals.size()));
  if (!(o.shape >= 0.0))
    throw Invalid_parameter("shape (P_beta) must be non-negative, got " + std::to_string(o.shape));
  if (!(o.planarity >= 0.0) || !std::isfinite(o.planarity))
    throw Invalid_parameter("planarity (T_Gamma0) must be a non-negative number, got " + std::to_string(o.planarity));
  internal::Pci_partitions<Traits> s(m, qrg, face_nonflatness, face_normals, o, traits);
  s.load();
  internal::Pci_merger<Traits> merger(s);
  if (o.merge_planar) merger.merge_planar();
  if (o.grow) {
    internal::Pci_grower<Traits>(s).grow_all();
    if (o.absorption == Pci_absorption::whole_neighbours) merger.absorb();
  }
  Bimonotone_layout L = make_bimonotone_layout(m, s.part, qrg.edge_is_feature);
  for (Bimonotone_partition& p : L.patches) p.planar = traits.is_planar(face_normals, p.faces, o.planarity);
  return L;
}

}  // namespace quadpart

#endif

