// Bad input is reported by exception; expected outcomes (an infeasible posture, a timeout) are
// status values in results and never throw. Only process boundaries catch.
#pragma once

#include <stdexcept>
#include <string>

namespace mcsp {

// Thrown for malformed input or misuse: a wrong vector size, an unknown name, a bad file. The
// message is meant for the user and names the offending file, element or field.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace mcsp

#define MCSP_THROW_UNLESS(cond, msg)                         \
  do {                                                       \
    if (!(cond)) throw ::mcsp::InputError(std::string(msg)); \
  } while (false)
