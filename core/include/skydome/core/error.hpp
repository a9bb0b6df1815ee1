#pragma once
// The two failures of the contract: bad input (exit 2) and a processing failure (exit 1).
// Messages name the file, the key or the line that is wrong, so the user can fix it.
#include <stdexcept>
#include <string>

namespace skydome {

/// The input cannot be used: a malformed manifest, a missing file, a value out of range. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The input was valid but the processing could not complete. Exit code 1.
class ProcessingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skydome
