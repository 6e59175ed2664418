#pragma once
// Errors raised by the theory library: every one names the bad value and the
// valid range, so a caller (CLI, LAMMPS style) can pass the message on as is.
#include <stdexcept>
#include <string>

namespace bagnold::theory {

class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws InvalidInput("<name> = <value> is outside <range>") unless ok.
void require(bool ok, const char* name, double value, const char* valid_range);

}  // namespace bagnold::theory
