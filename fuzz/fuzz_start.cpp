// Fuzzes the number-list parser behind --start X,Y[,YAW] (and the X,Y options of other
// commands). Oracle: a parse either throws InputError or returns exactly the requested count
// of finite numbers.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "gvdx/common/error.h"
#include "gvdx/io/cli_parse.h"

namespace {

void check(const std::string& text, std::size_t count, bool last_optional) {
  std::vector<double> v;
  try {
    v = gvdx::parseNumbers(text, count, "--start", last_optional);
  } catch (const gvdx::InputError&) {
    return;
  }
  if (v.size() != count) gvdx::fuzz::violated("wrong number of values", text);
  for (double x : v)
    if (!std::isfinite(x)) gvdx::fuzz::violated("non-finite value accepted", text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  check(text, 3, true);   // --start X,Y[,YAW]
  check(text, 2, false);  // --from/--to X,Y
  return 0;
}
