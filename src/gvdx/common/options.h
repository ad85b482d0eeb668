#pragma once
// Options structs describe their fields once, through visit(OptionVisitor&); loading YAML,
// applying --set, printing `gvdx config` and recording the config in result.json all walk that
// one description, so a key can never be readable but not printable, or documented but unchecked.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace gvdx {

/// Inclusive numeric bounds a field must satisfy.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

/// Bounds for a quantity that must be > 0 (for example a length or a rate).
inline constexpr Bounds kPositive{1e-12, std::numeric_limits<double>::infinity()};
inline constexpr Bounds kNonNegative{0.0, std::numeric_limits<double>::infinity()};

class OptionVisitor {
 public:
  virtual ~OptionVisitor() = default;
  virtual void field(std::string_view key, double& value, std::string_view doc, Bounds b = {}) = 0;
  virtual void field(std::string_view key, int& value, std::string_view doc, Bounds b = {}) = 0;
  virtual void field(std::string_view key, bool& value, std::string_view doc) = 0;
  /// A string from a fixed set of choices (empty choices: any string).
  virtual void field(std::string_view key, std::string& value, std::string_view doc,
                     const std::vector<std::string>& choices = {}) = 0;
  virtual void beginSection(std::string_view key, std::string_view doc) = 0;
  virtual void endSection() = 0;

  template <class Options>
  void section(std::string_view key, Options& options, std::string_view doc = {}) {
    beginSection(key, doc);
    options.visit(*this);
    endSection();
  }
};

/// Anything with a visit(OptionVisitor&) can be loaded and printed by gvdx/io/config.h.
class Configurable {
 public:
  virtual ~Configurable() = default;
  virtual void visit(OptionVisitor& v) = 0;
};

}  // namespace gvdx
