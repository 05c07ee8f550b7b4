//! \file exceptions.h
//! The exceptions quadpart throws. Every message names the offending element
//! (a face index, an edge by its two vertex indices, a vertex index, a file path).
#ifndef QUADPART_EXCEPTIONS_H
#define QUADPART_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace quadpart {

//! Base class of every quadpart exception.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

//! The input cannot be partitioned: not a pure-quad, edge- and vertex-manifold,
//! consistently oriented mesh with finite coordinates, an empty mesh, a missing or
//! unreadable file. (A structured torus is a valid input: layout completion cuts it.)
class Invalid_input : public Error {
public:
  using Error::Error;
};

//! A parameter has an unknown name or a value outside its range.
class Invalid_parameter : public Error {
public:
  using Error::Error;
};

//! A requested feature exists in the interface but has not been built yet.
class Not_available : public Error {
public:
  using Error::Error;
};

} // namespace quadpart

#endif
