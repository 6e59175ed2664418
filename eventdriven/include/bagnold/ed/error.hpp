#pragma once
// Errors raised by the ED engine. InvalidInput: a parameter outside its valid
// range (the message names the value and the range). CheckpointError: a
// checkpoint that is missing, truncated, corrupt or not ours.
#include <stdexcept>

namespace bagnold::ed {

class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace bagnold::ed
