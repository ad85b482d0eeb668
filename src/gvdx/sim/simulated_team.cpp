#include "gvdx/sim/simulated_team.h"

#include <cmath>
#include <sstream>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

std::string describe(Pose2 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

// Checked before any member that needs a valid start is built.
const OccupancyGrid& checkedTruth(const OccupancyGrid& truth, const std::vector<Pose2>& starts) {
  if (starts.empty()) throw InputError("a team needs at least one start pose");
  for (const Pose2& start : starts) {
    if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.yaw))
      throw InputError("start pose must be finite numbers");
    if (!truth.geometry().contains(start.position()))
      throw InputError("start pose " + describe(start) + " is outside the map");
  }
  return truth;
}

// Robot 0 keeps the seed a robot alone uses; the others get streams of their own.
std::uint64_t memberSeed(std::uint64_t seed, int rank) {
  return seed ^ (std::uint64_t(rank) * 0xbf58476d1ce4e5b9ull);
}

}  // namespace

SimulatedTeam::Member::Member(const RunConfig& config, Pose2 start_pose, std::uint64_t seed,
                              int rank)
    : laser(config.laser),
      nav(config.nav, config.robot, rank),
      rng(memberSeed(seed, rank)),
      pose_rng(memberSeed(seed, rank) ^ 0x9e3779b97f4a7c15ull),
      drift(config.localization, memberSeed(seed, rank) ^ 0x94d049bb133111ebull),
      start(start_pose),
      pose(start_pose) {}

SimulatedTeam::SimulatedTeam(const OccupancyGrid& truth, const RunConfig& config,
                             const std::vector<Pose2>& starts, std::uint64_t seed)
    : robot_(config.robot),
      dt_s_(config.sim.dt_s),
      scan_every_steps_(std::max(1, int(std::lround(1.0 / (config.laser.rate_hz * dt_s_))))),
      world_(checkedTruth(truth, starts)),
      localization_(config.localization),
      mapper_(truth.geometry(), config.mapper.forLaser(config.laser)) {
  if (localization_.drifts()) optimised_.emplace(mapper_);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    robots_.emplace_back(config, starts[i], seed, int(i));
    const Point2 at = starts[i].position();
    if (world_.discCollides(at, robot_.radius_m))
      throw InputError("start pose " + describe(starts[i]) +
                       " puts the robot in or against an obstacle");
    if (overlapsTeammate(int(i), at))
      throw InputError("start pose " + describe(starts[i]) + " overlaps another robot");
  }
  world_.setCoverageStart(starts.front().position());
  if (size() > 1) swept_by_.assign(world_.geometry().cellCount(), 0);
  for (int i = 0; i < size(); ++i) scanAndMap(i);
}

double SimulatedTeam::coverage() const {
  const std::size_t all = world_.coverageCells();
  return all ? double(covered_cells_) / double(all) : 1.0;
}

double SimulatedTeam::knownCoverage() const {
  const std::size_t all = world_.coverageCells();
  return all ? double(known_counted_cells_) / double(all) : 1.0;
}

double SimulatedTeam::sweptCoverage(int i) const {
  const std::size_t all = world_.coverageCells();
  return all ? double(robots_[i].swept_cells) / double(all) : 1.0;
}

Pose2 SimulatedTeam::believedPose(int i) const {
  const Member& m = robots_[i];
  return m.drift.believed(m.pose, m.path_m);
}

bool SimulatedTeam::overlapsTeammate(int i, Point2 centre) const {
  for (int j = 0; j < int(robots_.size()); ++j)
    if (j != i && distance(centre, robots_[j].pose.position()) < 2.0 * robot_.radius_m) return true;
  return false;
}

void SimulatedTeam::countChanges(const MapUpdate& update) {
  for (std::size_t k = 0; k < update.changed.size(); ++k) {
    const std::size_t i = update.changed[k];
    const bool was_known = update.previous[k] >= 0, known = mapper_.map()[i] >= 0;
    known_cells_ += std::size_t(known && !was_known);
    known_cells_ -= std::size_t(was_known && !known);
    if (world_.countsForCoverage(i)) {
      known_counted_cells_ += std::size_t(known && !was_known);
      known_counted_cells_ -= std::size_t(was_known && !known);
      const bool was_free = update.previous[k] == kFree, free = mapper_.map()[i] == kFree;
      covered_cells_ += std::size_t(free && !was_free);
      covered_cells_ -= std::size_t(was_free && !free);
    }
  }
}

// Replays the laser's walks (ScanTrace): each beam's cells from the sensor's cell, one step
// along x or y at a time, in the direction of the beam.
void SimulatedTeam::markSwept(int i) {
  Member& m = robots_[i];
  const ScanTrace& tr = m.trace;
  const GridGeometry& g = world_.geometry();
  const Cell origin{int(std::floor(tr.origin_grid.x)), int(std::floor(tr.origin_grid.y))};
  const std::uint8_t bit = std::uint8_t(1u << i);
  auto mark = [&](Cell c) {
    if (!g.contains(c)) return;
    const std::size_t index = g.index(c);
    if ((swept_by_[index] & bit) || !world_.countsForCoverage(index)) return;
    swept_by_[index] |= bit;
    ++m.swept_cells;
  };
  mark(origin);
  for (std::size_t b = 0; b + 1 < tr.begin.size(); ++b) {
    const double angle = tr.yaw + tr.angle_min + double(b) * tr.angle_increment;
    const int sx = std::cos(angle) > 0 ? 1 : -1, sy = std::sin(angle) > 0 ? 1 : -1;
    Cell c = origin;
    for (std::size_t k = tr.begin[b]; k < tr.begin[b + 1]; ++k) {
      (tr.along_x[k] ? c.x : c.y) += tr.along_x[k] ? sx : sy;
      mark(c);
    }
  }
}

void SimulatedTeam::scanAndMap(int i) {
  Member& m = robots_[i];
  m.laser.scan(world_, m.pose, m.rng, m.scan, &m.trace);
  const PoseDrift::Scan slam = m.drift.atScan(m.pose, m.path_m, m.time_s);
  const Pose2 jitter = scanJitter(localization_, m.pose_rng);
  if (optimised_) optimised_->integrate(jittered(m.pose, jitter), m.scan, &m.trace);
  const MapUpdate& update = slam.corrected
                                ? mapper_.adopt(*optimised_)
                                : mapper_.integrate(jittered(slam.pose, jitter), m.scan, &m.trace);
  countChanges(update);
  if (slam.corrected) m.nav.onPoseCorrection();
  for (Member& r : robots_) r.nav.onMapUpdate(update);
  if (!swept_by_.empty()) markSwept(i);
  last_update_ = &update;
}

SimulatedTeam::StepOutcome SimulatedTeam::step(int i) {
  Member& m = robots_[i];
  StepOutcome outcome;
  if (size() > 1) {
    others_.clear();
    for (int j = 0; j < size(); ++j)
      if (j != i) others_.push_back(believedPose(j).position());
    m.nav.setTeammates(others_);
  }
  Twist cmd = m.nav.step(mapper_.map(), believedPose(i), m.time_s, dt_s_);
  if (m.time_s < m.hold_until_s) cmd = {};
  const Pose2 next = integrateUnicycle(m.pose, cmd, dt_s_, robot_);
  m.velocity_mps = m.turn_rate_radps = 0.0;
  if (world_.discCollides(next.position(), robot_.radius_m)) {
    ++m.collisions;
    outcome.collided = true;
  } else if (overlapsTeammate(i, next.position())) {
    ++m.robot_collisions;
    outcome.robot_collided = true;
  } else {
    const double moved_m = distance(m.pose.position(), next.position());
    m.path_m += moved_m;
    m.velocity_mps = moved_m / dt_s_ * (cmd.linear_mps < 0.0 ? -1.0 : 1.0);
    m.turn_rate_radps = wrapAngle(next.yaw - m.pose.yaw) / dt_s_;
    m.pose = next;
  }
  m.time_s += dt_s_;
  m.motion_time_s += dt_s_;
  if (++m.steps % scan_every_steps_ == 0) {
    scanAndMap(i);
    outcome.scanned = true;
  }
  return outcome;
}

}  // namespace gvdx
