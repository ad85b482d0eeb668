#include "gvdx/sim/laser.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "gvdx/common/error.h"
#include "gvdx/grid/ray.h"

namespace gvdx {

Laser::Laser(LaserOptions options) : options_(options), no_return_(options.noReturnReading()) {
  if (!(options.range_min_m < options.range_max_m))
    throw InputError("laser.range_min_m must be below laser.range_max_m");
}

// An exact walk through every cell the beam pierces (Amanatides and Woo) on the ground truth
// padded with a blocked border, so the loop needs no bounds checks: the border stops every beam.
// The walk starts from the unpadded grid point, as the mapper's walks do, so that its steps are
// exactly the ones the mapper would take (the padding only offsets the index).
namespace {

// The padded index of the cell of grid point start, or -1 if it is outside the padded map or
// blocked (every beam's range is then 0).
long startCell(const World& world, Point2 start) {
  const GridGeometry& g = world.geometry();
  const Point2 padded = start + Point2{1.0, 1.0};
  if (padded.x < 0.0 || padded.y < 0.0 || padded.x >= g.width() + 2.0 ||
      padded.y >= g.height() + 2.0)
    return -1;
  const long index = long(std::floor(padded.y)) * world.paddedWidth() + long(std::floor(padded.x));
  return world.paddedBlocked()[std::size_t(index)] ? -1 : index;
}

}  // namespace

double Laser::castRay(const World& world, Point2 start, Point2 dir, std::uint8_t* along_x,
                      std::size_t& steps, double& chord_m) const {
  const GridGeometry& g = world.geometry();
  const std::uint8_t* blocked = world.paddedBlocked().data();
  const double range = options_.range_max_m / g.resolution();
  steps = 0;
  long index = startCell(world, start);
  if (index < 0) return 0.0;
  RayWalk walk(start, dir, world.paddedWidth());
  const long max_steps = cellsCrossed(start, start + range * dir);
  for (long k = 0; k < max_steps; ++k) {
    const double t = walk.advance(index, along_x[k]);
    if (blocked[index]) {
      steps = std::size_t(k + 1);
      const RayWalk::State w = walk.state();  // its next crossing leaves the blocked cell
      chord_m = (std::min(w.next_x, w.next_y) - t) * g.resolution();
      return t * g.resolution();
    }
  }
  steps = std::size_t(max_steps);
  return std::numeric_limits<double>::infinity();
}

namespace {
using Double2 = double __attribute__((vector_size(16)));  // one SSE2 register
using Long2 = long long __attribute__((vector_size(16)));
Double2 select(Long2 mask, Double2 a, Double2 b) {  // a where mask is set, else b
  return Double2((Long2(a) & mask) | (Long2(b) & ~mask));
}
}  // namespace

// Beams walked two to a pair of registers, kPairs pairs side by side: each step of a walk waits
// for its previous step's comparison and addition, and alone its axis branch is mispredicted
// wherever the axes alternate irregularly; a pair does both comparisons in one instruction and
// selects without a branch, and two pairs give the processor two independent chains of steps to
// overlap. The arithmetic is RayWalk's, lane by lane, so the steps and ranges are castRay's. A
// lane that is done parks on the start cell (free) and stops moving until every lane is done;
// it keeps writing steps into the rest of its beam's room (each beam's room holds its longest
// walk).
template <int kPairs>
void Laser::castBeams(const World& world, Point2 start, const Point2* dirs,
                      std::uint8_t* const* along_x, std::size_t* steps, double* ranges_m,
                      double* chords_m) const {
  constexpr int kLanes = 2 * kPairs;
  const GridGeometry& g = world.geometry();
  const std::uint8_t* blocked = world.paddedBlocked().data();
  const double range = options_.range_max_m / g.resolution();
  const long first = startCell(world, start);
  if (first < 0) {
    for (int l = 0; l < kLanes; ++l) {
      steps[l] = 0;
      ranges_m[l] = 0.0;
    }
    return;
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr long kNever = std::numeric_limits<long>::max();  // a done lane's max_steps
  Double2 next_x[kPairs], next_y[kPairs], delta_x[kPairs], delta_y[kPairs];
  long index[kLanes], step_x[kLanes], step_y[kLanes], max_steps[kLanes];
  int live = 0;
  for (int l = 0; l < kLanes; ++l) {
    const Point2 dir = dirs[l];
    const RayWalk::State w = RayWalk(start, dir, world.paddedWidth()).state();
    const int p = l / 2, q = l % 2;
    next_x[p][q] = w.next_x;
    next_y[p][q] = w.next_y;
    delta_x[p][q] = w.delta_x;
    delta_y[p][q] = w.delta_y;
    index[l] = first;
    step_x[l] = w.step_x;
    step_y[l] = w.step_y;
    max_steps[l] = cellsCrossed(start, start + range * dir);
    steps[l] = 0;
    if (max_steps[l] == 0) {  // done before the first step
      ranges_m[l] = kInf;
      step_x[l] = step_y[l] = 0;
      max_steps[l] = kNever;
    } else {
      ++live;
    }
  }
  // The step at which the next lane runs out of range: one test a step instead of one a lane.
  long next_end = *std::min_element(max_steps, max_steps + kLanes);
  for (long k = 1; live > 0; ++k) {
    Double2 t[kPairs];
    bool stop = false;
    for (int p = 0; p < kPairs; ++p) {
      const Long2 x = next_x[p] < next_y[p];
      t[p] = select(x, next_x[p], next_y[p]);
      next_x[p] += select(x, delta_x[p], Double2{0.0, 0.0});
      next_y[p] += select(x, Double2{0.0, 0.0}, delta_y[p]);
      for (int q = 0; q < 2; ++q) {
        const int l = 2 * p + q;
        const bool along = x[q] != 0;
        index[l] += along ? step_x[l] : step_y[l];
        along_x[l][k - 1] = std::uint8_t(along);  // a done lane writes on past its steps
        stop |= blocked[index[l]] != 0;
      }
    }
    if (!stop && k != next_end) continue;
    for (int l = 0; l < kLanes; ++l) {
      const bool hit = blocked[index[l]] != 0;
      if (!hit && k != max_steps[l]) continue;
      const int p = l / 2, q = l % 2;
      ranges_m[l] = hit ? t[p][q] * g.resolution() : kInf;
      // The lane's next crossing (its state was advanced past the entry) leaves the cell.
      if (hit) chords_m[l] = (std::min(next_x[p][q], next_y[p][q]) - t[p][q]) * g.resolution();
      steps[l] = std::size_t(k);
      index[l] = first;
      step_x[l] = step_y[l] = 0;
      max_steps[l] = kNever;
      --live;
    }
    next_end = *std::min_element(max_steps, max_steps + kLanes);
  }
}

const std::vector<Point2>& BeamDirections::compute(const LaserScan& scan, double yaw) {
  const std::size_t n = scan.ranges.size();
  if (relative_.size() != n || angle_min_ != scan.angle_min || increment_ != scan.angle_increment) {
    angle_min_ = scan.angle_min;
    increment_ = scan.angle_increment;
    relative_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = angle_min_ + double(i) * increment_;
      relative_[i] = {std::cos(a), std::sin(a)};
    }
  }
  const double c = std::cos(yaw), s = std::sin(yaw);
  rotated_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    rotated_[i] = {c * relative_[i].x - s * relative_[i].y,
                   s * relative_[i].x + c * relative_[i].y};
  return rotated_;
}

float Laser::reading(double range_m, double cos_incidence, std::mt19937_64& rng,
                     std::normal_distribution<double>& unit_noise) const {
  if (!std::isfinite(range_m)) return no_return_;
  if (options_.dropsReturns()) {
    const double lost =
        options_.dropout_rate + options_.glancing_dropout_rate * (1.0 - cos_incidence);
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < lost) return no_return_;
  }
  if (options_.noisy()) range_m += options_.noiseStddev_m(range_m) * unit_noise(rng);
  if (range_m >= options_.range_max_m) return no_return_;  // beyond the range: no return
  return float(std::max(range_m, 0.0));
}

void Laser::scan(const World& world, Pose2 pose, std::mt19937_64& rng, LaserScan& out,
                 ScanTrace* trace) const {
  out.angle_min = options_.angleMin();
  out.angle_increment = options_.angleIncrement();
  out.range_min = options_.range_min_m;
  out.range_max = options_.range_max_m;
  out.ranges.resize(std::size_t(options_.beams));
  ScanTrace& tr = trace ? *trace : scratch_;
  const GridGeometry& g = world.geometry();
  tr.origin_grid = g.toGrid(pose.position());
  tr.yaw = pose.yaw;
  tr.angle_min = out.angle_min;
  tr.angle_increment = out.angle_increment;
  tr.begin.resize(out.ranges.size() + 1);
  // Room for the longest walk of every beam (cellsCrossed over the range is at most
  // 2 ceil(range) + 2), so that the walks write without a capacity test.
  const auto per_beam = std::size_t(2.0 * std::ceil(options_.range_max_m / g.resolution()) + 2.0);
  tr.along_x.resize(out.ranges.size() * per_beam);
  const std::vector<Point2>& dirs = directions_.compute(out, pose.yaw);
  // One distribution per scan: it hands out its normal variates in pairs.
  std::normal_distribution<double> unit_noise(0.0, 1.0);
  const bool modelled = options_.noisy() || options_.dropsReturns();
  std::size_t used = 0;
  const std::size_t n = out.ranges.size();
  for (std::size_t i = 0; i < n;) {
    constexpr std::size_t kMaxBeams = 4;
    double r[kMaxBeams], chord[kMaxBeams] = {};
    std::size_t steps[kMaxBeams];
    const std::size_t beams = i + kMaxBeams <= n ? kMaxBeams : (i + 2 <= n ? 2 : 1);
    // Beam b's steps go b beams' rooms further on, then move up behind the ones before.
    std::uint8_t* at[kMaxBeams];
    for (std::size_t b = 0; b < beams; ++b) at[b] = tr.along_x.data() + used + b * per_beam;
    if (beams == kMaxBeams)
      castBeams<kMaxBeams / 2>(world, tr.origin_grid, &dirs[i], at, steps, r, chord);
    else if (beams == 2)
      castBeams<1>(world, tr.origin_grid, &dirs[i], at, steps, r, chord);
    else
      r[0] = castRay(world, tr.origin_grid, dirs[i], at[0], steps[0], chord[0]);
    for (std::size_t b = 1, end = steps[0]; b < beams; end += steps[b++])
      std::memmove(at[0] + end, at[b], steps[b]);
    for (std::size_t b = 0; b < beams; ++b, ++i) {
      tr.begin[i] = used;
      used += steps[b];
      if (!modelled) {
        out.ranges[i] = std::isfinite(r[b]) ? float(r[b]) : no_return_;
        continue;
      }
      // The walk's last step entered the surface: along x through a face whose normal is x.
      const bool along_x = steps[b] > 0 && tr.along_x[used - 1] != 0;
      out.ranges[i] = reading(r[b] + 0.5 * chord[b], std::abs(along_x ? dirs[i].x : dirs[i].y), rng,
                              unit_noise);
    }
  }
  tr.begin.back() = used;
}

}  // namespace gvdx
