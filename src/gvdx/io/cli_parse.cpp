#include "gvdx/io/cli_parse.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "gvdx/common/error.h"

namespace gvdx {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return parts;
}

std::vector<int> parseTeamSizes(const std::string& text) {
  std::vector<int> sizes;
  for (const std::string& k : splitCommas(text)) {
    char* end = nullptr;
    const long v = std::strtol(k.c_str(), &end, 10);
    if (k.empty() || *end != '\0' || v < 1 || v > 8)
      throw InputError("--robots: '" + k + "' is not a team size from 1 to 8");
    sizes.push_back(int(v));
  }
  return sizes;
}

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* what,
                                 bool last_optional) {
  std::vector<double> out;
  for (const std::string& part : splitCommas(text)) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || errno == ERANGE || !std::isfinite(v))
      throw InputError(std::string(what) + " '" + text + "': '" + part +
                       "' is not a finite number");
    out.push_back(v);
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
