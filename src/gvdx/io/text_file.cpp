#include "gvdx/io/text_file.h"

#include <fstream>
#include <stdexcept>

namespace gvdx {

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot write the file");
}

}  // namespace gvdx
