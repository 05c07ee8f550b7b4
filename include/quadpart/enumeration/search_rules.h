//! \file enumeration/search_rules.h
//! The public choices and outcomes of the motorcycle-graph search of
//! enumeration/enumerate_motorcycle_graphs.h (thesis 4.3.1): the dangling-track rule, the
//! order in which coordinates are fixed, and why a search stopped early.
#ifndef QUADPART_ENUMERATION_SEARCH_RULES_H
#define QUADPART_ENUMERATION_SEARCH_RULES_H

#include <cstdint>

namespace quadpart {

//! The dangling-track rule of the enumerator (thesis 4.3.1).
enum class Enumeration_rule : std::uint8_t {
  b4,       //!< B4, four branches: every valid coordinate vector exactly once
  b4_prime  //!< B4′, two branches: no non-penetrated cracks; every motorcycle graph at least once
};

//! Why a search stopped early.
enum class Enumeration_stop : std::uint8_t { none, visitor, max_graphs, time_limit };

//! The order in which the search fixes the separatrices: each one followed by its
//! opposite, then breadth first along the crossings, so that coupled coordinates are
//! fixed close together and inconsistencies show early. `natural` is 0, 1, …, n − 1
//! (the thesis' order). The order does not change the results.
enum class Search_order : std::uint8_t { coupled, natural };

}  // namespace quadpart

#endif
