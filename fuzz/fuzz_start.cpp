// Fuzzes the number-list parser behind --start X,Y[,YAW] (and the X,Y options of other
// commands). Oracle: a parse either throws InputError or returns exactly the requested count
// of finite numbers.

#include "targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gvdx::fuzz::startTarget(data, size);
}
