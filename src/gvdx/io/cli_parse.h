#pragma once
// Strict parsing of command-line values shared by the front ends (and fuzzed by fuzz/).
// Every problem is an InputError naming the option.

#include <cstddef>
#include <string>
#include <vector>

namespace gvdx {

/// Parses "a,b[,c...]" into exactly `count` finite numbers (or count - 1 when the last one may
/// be omitted and defaults to 0). `what` names the option in errors.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* what,
                                 bool last_optional = false);

}  // namespace gvdx
