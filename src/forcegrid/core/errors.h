#pragma once
// Typed exceptions. Bad input from a user is InvalidInput or GeometryError (the CLI exits 2);
// anything else that escapes is an internal failure (exit 1).
#include <stdexcept>
#include <string>

namespace forcegrid {

//! The user gave something that cannot be used: a missing file, a bad value, an unknown name.
class InvalidInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! A surface that cannot be read or meshed as given (not a surface, a broken boundary).
class GeometryError : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

//! An algorithm that could not finish on valid input: an internal failure.
class MeshingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! A linear solve that could not finish (a factorisation that failed on a model the input checks
//! let through): an internal failure.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace forcegrid
