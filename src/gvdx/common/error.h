#pragma once
// Typed errors for expected failures. Front ends map InputError to exit code 2.

#include <stdexcept>
#include <string>

namespace gvdx {

/// Bad input from outside (a file, a config key, a command-line value). The message names the
/// input and the problem, ready to show a user.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gvdx
