//! \file bimonotone/partition_configuration_options.h
//! The options of the partition configuration improvement (PCI, thesis 3.6.1 and 3.6.3):
//! `improve_partition_configuration` (bimonotone/improve_partition_configuration.h), which
//! runs the planar merge (bimonotone/internal/pci_planar_merge.h) and the partition growth
//! (bimonotone/internal/pci_growth.h).
#ifndef QUADPART_BIMONOTONE_PARTITION_CONFIGURATION_OPTIONS_H
#define QUADPART_BIMONOTONE_PARTITION_CONFIGURATION_OPTIONS_H

namespace quadpart {

//! When a neighbour that lost faces to a grown partition is re-partitioned (3.6.3).
enum class Pci_neighbour_split {
  //! When its remaining faces are not one bi-monotone region, or when their shape breaks
  //! the shape control: no two successive rows and no two successive columns satisfy
  //! ζ ≤ P_β throughout (3.6.3 "Shape control ... as with the QRG process"). The default:
  //! with P_β = 0 every partition stays a rectangle of equal rows.
  shape_control,
  //! Only when its remaining faces are not one bi-monotone region (the thesis' words for
  //! "Bi-monotonicity" alone).
  bimonotone_only
};

//! What a growing step may do to the neighbours it takes faces from (3.6.3).
enum class Pci_neighbour_policy {
  //! A poly-chord is added only when every neighbour it takes faces from loses all of
  //! them or keeps the rest as one partition (one bi-monotone region that, per
  //! `Pci_neighbour_split`, needs no split); otherwise the side is processed. The number
  //! of partitions then never rises (the thesis only observes that it "is seen to
  //! decrease"). The default; a deviation.
  keep_whole,
  //! The thesis: any poly-chord is added, and neighbours made non-monotone are split
  //! into bi-monotone partitions (by QRG, 3.5); the number of partitions may rise.
  split
};

//! Whether a merge of two partitions in PCI (3.6.1 planar merge) needs the shape control.
enum class Pci_merge_shape {
  //! The union's rows or its columns, in order, have successive lengths with ζ ≤ P_β
  //! (3.6.3: the PCI process takes shape control into account "as with the QRG process").
  //! The default; a reading (3.6.1 itself names no shape condition).
  shape_control,
  //! A bi-monotone union suffices (3.6.1's words plus the bi-monotone check); P_β plays
  //! no part in the planar merge.
  bimonotone_only
};

//! Whether whole neighbouring partitions are merged after the growing of 3.6.3.
enum class Pci_absorption {
  //! The thesis: a processed partition never changes again, so it keeps a neighbour beside
  //! it even when the two would make one admissible partition.
  off,
  //! After the growing, two neighbours with no feature-curve edge between them merge when
  //! their union is bi-monotone (one grid, no slit, no extraordinary vertex inside) and
  //! meets the shape control ζ ≤ P_β (as `Pci_merge_shape::shape_control`); smallest pairs
  //! first. Thesis Fig. 3.8: grown-over neighbours "disappear". The default; a deviation.
  whole_neighbours
};

//! Parameters of PCI (doc/decisions.md keys `shape` = P_β, `planarity` = T_Γ0).
struct Partition_configuration_options {
  double shape = 0.2;        //!< P_β ≥ 0 (3.5, 3.6.3; ζ ≤ P_β)
  double planarity = 0.001;  //!< T_Γ0 ≥ 0 (3.6.1)
  bool merge_planar = true;  //!< 3.6.1 merging (off: only `planar` flags are set)
  bool grow = true;          //!< 3.6.3 partition growing (off: only 3.6.1)
  Pci_neighbour_policy neighbour_policy = Pci_neighbour_policy::keep_whole;
  Pci_neighbour_split neighbour_split = Pci_neighbour_split::shape_control;
  Pci_merge_shape planar_merge_shape = Pci_merge_shape::shape_control;  //!< 3.6.1 merge condition
  Pci_absorption absorption = Pci_absorption::whole_neighbours;         //!< after 3.6.3 (needs `grow`)
};

}  // namespace quadpart

#endif
