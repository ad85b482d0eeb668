#pragma once
// Writing a whole text file.

#include <string>

namespace gvdx {

/// Writes text to path, throwing std::runtime_error naming the path on failure.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace gvdx
