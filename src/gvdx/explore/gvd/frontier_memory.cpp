#include "gvdx/explore/gvd/frontier_memory.h"

#include <cmath>

namespace gvdx {

int FrontierMemory::stamp(const std::vector<HeuristicFrontier>& local, double time_s) {
  int created = 0;
  const double r2 = match_radius_m_ * match_radius_m_;
  for (const HeuristicFrontier& f : local) {
    int best = -1;
    double best_d2 = r2;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      const Point2 d = records_[i].position - f.position;
      const double d2 = d.x * d.x + d.y * d.y;
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = int(i);
      }
    }
    if (best >= 0) {
      records_[std::size_t(best)].position = f.position;
    } else {
      records_.push_back({f.position, time_s});
      ++created;
    }
  }
  return created;
}

int FrontierMemory::nearest(Point2 p) const {
  int best = -1;
  double best_m = match_radius_m_;
  for (std::size_t i = 0; i < records_.size(); ++i) {
    const Point2 q = records_[i].position;
    if (std::abs(q.x - p.x) > best_m || std::abs(q.y - p.y) > best_m) continue;  // no hypot
    const double d = distance(q, p);
    if (d <= best_m) {
      best_m = d;
      best = int(i);
    }
  }
  return best;
}

void FrontierMemory::keepOnly(std::vector<int>& records) {
  std::vector<int> remap(records_.size(), -1);
  std::vector<Record> kept;
  for (int& r : records)
    if (r >= 0) {
      int& m = remap[std::size_t(r)];
      if (m < 0) {
        m = int(kept.size());
        kept.push_back(records_[std::size_t(r)]);
      }
      r = m;
    }
  records_ = std::move(kept);
}

}  // namespace gvdx
