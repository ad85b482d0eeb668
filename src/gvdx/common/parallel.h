#pragma once
// Work split over a few threads, for the searches whose parts are independent (the tour's
// matrix rows, a whole-map frontier search's standing map and flood).

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace gvdx {

// fn(0) ... fn(n - 1) on up to `threads` threads, the calling one among them, the indices
// interleaved: fn must write only what belongs to its index. What fn throws on a helper is
// thrown again here once all have finished; where no more threads start, the calling one does
// their share.
template <class Fn>
void forEachOnThreads(std::size_t n, int threads, Fn&& fn) {
  const std::size_t stride =
      std::min(std::size_t(std::max(threads, 1)), std::max<std::size_t>(n, 1));
  const auto from = [&](std::size_t start) {
    for (std::size_t i = start; i < n; i += stride) fn(i);
  };
  std::vector<std::exception_ptr> errors(stride);
  {
    std::vector<std::jthread> helpers;
    std::size_t started = 1;
    try {
      for (; started < stride; ++started)
        helpers.emplace_back([&from, &errors, started] {
          try {
            from(started);
          } catch (...) {
            errors[started] = std::current_exception();
          }
        });
    } catch (const std::system_error&) {
    }
    for (std::size_t t = started; t < stride; ++t) from(t);
    from(0);
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace gvdx
