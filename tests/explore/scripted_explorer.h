#pragma once
// An explorer that plays a script of decisions and records every input it gets: the tests of the
// decision loop and of the front ends that drive it (the simulator, the ROS node's bridge).

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "gvdx/explore/explorer.h"

namespace gvdx::testing {

/// FNV-1a over a map's size and cells: equal hashes, the same map (as far as a test cares).
inline std::uint64_t mapHash(const OccupancyGrid& map) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(std::uint64_t(map.geometry().width()));
  mix(std::uint64_t(map.geometry().height()));
  for (const std::int8_t v : map.data()) mix(std::uint8_t(v));
  return h;
}

struct DecideInput {
  double time_s;
  DecisionReason reason;
  std::optional<Point2> previous_goal;
  Pose2 robot;
  std::uint64_t map_hash;
};

struct ObserveInput {
  double time_s;
  std::uint64_t map_hash;
};

/// What the explorer was given, kept after the explorer itself has gone.
struct Recording {
  std::vector<DecideInput> decides;
  std::vector<ObserveInput> observes;  ///< those that changed the map
  std::vector<OccupancyGrid> maps;     ///< the map at each of observes, when keepMaps() was set
};

class ScriptedExplorer final : public Explorer {
 public:
  /// Decides script[k] at its k-th decision, then finished. Asks for a decision in its n-th
  /// observe() (counting those that changed the map, from 0) for every n in ask_on_observe.
  ScriptedExplorer(std::vector<Decision> script, std::set<int> ask_on_observe = {})
      : script_(std::move(script)), ask_on_observe_(std::move(ask_on_observe)) {}

  std::string_view name() const override { return "scripted"; }
  bool observe(const OccupancyGrid& map, const MapChange&, Pose2, double time_s,
               Profiler*) override {
    const std::uint64_t hash = mapHash(map);
    if (hash == last_hash_) return false;
    last_hash_ = hash;
    recording_->observes.push_back({time_s, hash});
    if (keep_maps_) recording_->maps.push_back(map);
    return ask_on_observe_.count(int(recording_->observes.size()) - 1) > 0;
  }
  Decision decide(const DecisionContext& c, Profiler*) override {
    recording_->decides.push_back({c.time_s, c.reason, c.previous_goal, c.robot, mapHash(c.map)});
    const std::size_t k = recording_->decides.size() - 1;
    return k < script_.size() ? script_[k] : Decision::finished();
  }
  FrontierRule frontierRule() const override { return {1e9}; }  // its finish is never questioned

  std::shared_ptr<const Recording> recording() const { return recording_; }
  /// Keep a copy of the map at every observe() (to replay a run to another front end).
  void keepMaps() { keep_maps_ = true; }

 private:
  std::vector<Decision> script_;
  std::set<int> ask_on_observe_;
  std::uint64_t last_hash_ = 0;
  bool keep_maps_ = false;
  std::shared_ptr<Recording> recording_ = std::make_shared<Recording>();
};

}  // namespace gvdx::testing
