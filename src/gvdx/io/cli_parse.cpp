#include "gvdx/io/cli_parse.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "gvdx/common/error.h"

namespace gvdx {

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* what,
                                 bool last_optional) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || errno == ERANGE || !std::isfinite(v))
      throw InputError(std::string(what) + " '" + text + "': '" + part +
                       "' is not a finite number");
    out.push_back(v);
    start = comma + 1;
  }
  if (last_optional && out.size() + 1 == count) out.push_back(0.0);
  if (out.size() != count)
    throw InputError(std::string(what) + " '" + text + "': expected " + std::to_string(count) +
                     " comma-separated numbers");
  return out;
}

std::string formatDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf, nan
  return s;
}

std::string formatNumbers(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out += ',';
    out += formatDouble(v);
  }
  return out;
}

}  // namespace gvdx
