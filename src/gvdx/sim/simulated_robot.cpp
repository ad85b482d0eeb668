#include "gvdx/sim/simulated_robot.h"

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
const OccupancyGrid& checkedTruth(const OccupancyGrid& truth, Pose2 start) {
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.yaw))
    throw InputError("start pose must be finite numbers");
  if (!truth.geometry().contains(start.position()))
    throw InputError("start pose " + describe(start) + " is outside the map");
  return truth;
}

}  // namespace

SimulatedRobot::SimulatedRobot(const OccupancyGrid& truth, const RunConfig& config, Pose2 start,
                               std::uint64_t seed)
    : robot_(config.robot),
      dt_s_(config.sim.dt_s),
      scan_every_steps_(std::max(1, int(std::lround(1.0 / (config.laser.rate_hz * dt_s_))))),
      world_(checkedTruth(truth, start)),
      laser_(config.laser),
      localization_(config.localization),
      mapper_(truth.geometry(), config.mapper),
      nav_(config.nav, config.robot),
      rng_(seed),
      pose_rng_(seed ^ 0x9e3779b97f4a7c15ull),
      pose_(start) {
  if (world_.discCollides(start.position(), robot_.radius_m))
    throw InputError("start pose " + describe(start) + " puts the robot in or against an obstacle");
  world_.setCoverageStart(start.position());
  scanAndMap();
}

double SimulatedRobot::coverage() const {
  const std::size_t all = world_.coverageCells();
  return all ? double(covered_cells_) / double(all) : 1.0;
}

double SimulatedRobot::knownCoverage() const {
  const std::size_t all = world_.coverageCells();
  return all ? double(known_counted_cells_) / double(all) : 1.0;
}

void SimulatedRobot::scanAndMap() {
  laser_.scan(world_, pose_, rng_, scan_, &trace_);
  const MapUpdate& update =
      mapper_.integrate(mapperPose(localization_, pose_, pose_rng_), scan_, &trace_);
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
  nav_.onMapUpdate(update);
  last_update_ = &update;
}

SimulatedRobot::StepOutcome SimulatedRobot::step() {
  StepOutcome outcome;
  const Twist cmd = nav_.step(mapper_.map(), pose_, time_s_, dt_s_);
  const Pose2 next = integrateUnicycle(pose_, cmd, dt_s_, robot_);
  velocity_mps_ = turn_rate_radps_ = 0.0;
  if (world_.discCollides(next.position(), robot_.radius_m)) {
    ++collisions_;
    outcome.collided = true;
  } else {
    const double moved_m = distance(pose_.position(), next.position());
    path_m_ += moved_m;
    velocity_mps_ = moved_m / dt_s_ * (cmd.linear_mps < 0.0 ? -1.0 : 1.0);
    turn_rate_radps_ = wrapAngle(next.yaw - pose_.yaw) / dt_s_;
    pose_ = next;
  }
  time_s_ += dt_s_;
  motion_time_s_ += dt_s_;
  if (++steps_ % scan_every_steps_ == 0) {
    scanAndMap();
    outcome.scanned = true;
  }
  return outcome;
}

}  // namespace gvdx
