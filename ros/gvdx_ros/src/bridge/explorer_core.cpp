// ExplorerCore over gvdx::Explorer and gvdx::DecisionLoop (C++20, no ROS headers): keeps the
// map the explorers see, turns whole maps and updates into the MapChange the Explorer contract
// asks for, and lets the core's decision loop say when to decide: one explorer and loop per
// robot of a team over the one map, each polled with the others as its teammates.
#include "bridge_internal.h"
#include "gvdx/explore/decision_loop.h"
#include "gvdx/explore/registry.h"

namespace gvdx_ros {
namespace {

using detail::toCore;

// One robot's explorer, its decision loop and its no-progress watch.
struct Member {
  Member(const gvdx::RunConfig& config, std::unique_ptr<gvdx::Explorer> e)
      : explorer(std::move(e)), loop(*explorer, config.loop), progress(config.loop) {}
  std::unique_ptr<gvdx::Explorer> explorer;
  gvdx::DecisionLoop loop;
  gvdx::GoalProgressWatch progress;
};

class CoreExplorer final : public ExplorerCore {
 public:
  CoreExplorer(const gvdx::RunConfig& config,
               std::vector<std::unique_ptr<gvdx::Explorer>> explorers) {
    members_.reserve(explorers.size());  // a loop refers to its explorer: no reallocation
    for (auto& e : explorers) members_.emplace_back(config, std::move(e));
  }

  int robots() const override { return int(members_.size()); }

  using ExplorerCore::setMap;
  void setMap(const Grid& grid, const std::vector<Pose>& robots, double time_s) override {
    checkPoses(robots);
    const gvdx::GridGeometry g = detail::translateErrors("map", [&] {
      return gvdx::GridGeometry(grid.width, grid.height, grid.resolution,
                                {grid.origin_x, grid.origin_y});
    });
    if (grid.data.size() != g.cellCount()) throw BridgeInputError("map: data size mismatch");
    if (!map_ || !(map_->geometry() == g)) {
      map_.emplace(g);
      map_->data() = grid.data;
      const gvdx::MapChange change{gvdx::CellBox::of(g), nullptr, true};
      for (std::size_t i = 0; i < members_.size(); ++i)
        members_[i].loop.observe(*map_, change, toCore(robots[i]), time_s, nullptr);
      return;
    }
    changed_.clear();
    gvdx::CellBox box;
    auto& cells = map_->data();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i] == grid.data[i]) continue;
      cells[i] = grid.data[i];
      changed_.push_back(i);
      box.extend(g.cellAt(i));
    }
    observe(box, robots, time_s);
  }

  using ExplorerCore::updateMap;
  void updateMap(const Box& b, const std::vector<std::int8_t>& data,
                 const std::vector<Pose>& robots, double time_s) override {
    checkPoses(robots);
    if (!map_) return;
    if (data.size() != std::size_t(b.width()) * std::size_t(b.height()))
      throw BridgeInputError("map update: data size mismatch");
    const gvdx::GridGeometry& g = map_->geometry();
    changed_.clear();
    gvdx::CellBox box;
    const gvdx::CellBox clip = gvdx::CellBox{b.x0, b.y0, b.x1, b.y1}.clippedTo(g);
    for (int y = clip.y0; y < clip.y1; ++y) {
      for (int x = clip.x0; x < clip.x1; ++x) {
        const std::int8_t v =
            data[std::size_t(y - b.y0) * std::size_t(b.width()) + std::size_t(x - b.x0)];
        std::int8_t& cell = map_->at({x, y});
        if (cell == v) continue;
        cell = v;
        changed_.push_back(g.index({x, y}));
        box.extend({x, y});
      }
    }
    observe(box, robots, time_s);
  }

  bool hasMap() const override { return map_.has_value(); }

  double knownFraction() const override {
    if (!map_ || map_->data().empty()) return 0.0;
    std::size_t known = 0;
    for (auto v : map_->data()) known += std::size_t(v >= 0);
    return double(known) / double(map_->data().size());
  }

  void start(double time_s, int robot) override { at(robot).loop.start(time_s); }
  bool warmingUp(double time_s, int robot) const override {
    return members_.at(std::size_t(robot)).loop.warmingUp(time_s);
  }
  void request(int robot) override { at(robot).loop.request(); }
  void goalEnded(Outcome outcome, int robot) override {
    static constexpr gvdx::GoalOutcome kOutcomes[] = {
        gvdx::GoalOutcome::kReached, gvdx::GoalOutcome::kFailed, gvdx::GoalOutcome::kPreempted};
    at(robot).loop.goalEnded(kOutcomes[int(outcome)]);
  }

  using ExplorerCore::poll;
  std::optional<Decision> poll(const std::vector<Pose>& robots, double time_s, int robot) override {
    checkPoses(robots);
    if (!map_) return std::nullopt;
    team_.clear();  // the others as they stand, with the goals their loops handed out
    for (std::size_t j = 0; j < members_.size(); ++j)
      if (int(j) != robot) team_.push_back({{robots[j].x, robots[j].y}, members_[j].loop.goal()});
    const auto polled =
        at(robot).loop.poll(*map_, toCore(robots[std::size_t(robot)]), time_s, nullptr, team_);
    if (!polled) return std::nullopt;
    return decisionOf(*polled);
  }

  void watchProgress(const Pose& goal, const Pose& pose, double time_s, int robot) override {
    at(robot).progress.start({goal.x, goal.y}, {pose.x, pose.y}, time_s);
  }
  void restartProgressClock(double time_s, int robot) override {
    at(robot).progress.restartClock(time_s);
  }
  bool progressStalled(const Pose& pose, double time_s, int robot) override {
    return at(robot).progress.stalled({pose.x, pose.y}, time_s);
  }
  double progressTimeout() const override { return members_.front().progress.timeout_s(); }

  Picture picture(int robot) const override {
    Picture p;
    const gvdx::ExplorerPicture e = members_.at(std::size_t(robot)).explorer->picture();
    if (map_) {
      for (const auto& c : e.gvd_cells) {
        const auto w = map_->geometry().centerOf(c);
        p.gvd.push_back({w.x, w.y});
      }
    }
    for (const auto& q : e.local_frontiers) p.local_frontiers.push_back({q.x, q.y});
    for (const auto& q : e.global_frontiers) p.global_frontiers.push_back({q.x, q.y});
    for (const auto& q : e.tour) p.tour.push_back({q.x, q.y});
    return p;
  }

 private:
  static Decision decisionOf(const gvdx::DecisionLoop::Polled& polled) {
    const gvdx::Decision& d = polled.decision;
    Decision out;
    out.wall_ms = polled.wall_ms;
    out.strategy = std::string(d.strategy);
    switch (d.kind) {
      case gvdx::Decision::Kind::kGoal:
        out.kind = Decision::Kind::kGoal;
        out.goal = {d.goal.x, d.goal.y, d.goal_yaw.value_or(0.0)};
        out.has_yaw = d.goal_yaw.has_value();
        break;
      case gvdx::Decision::Kind::kFinished:
        out.kind = Decision::Kind::kFinished;
        break;
      case gvdx::Decision::Kind::kKeepGoal:
        out.kind = Decision::Kind::kKeepGoal;
        break;
    }
    return out;
  }

  Member& at(int robot) { return members_.at(std::size_t(robot)); }

  void checkPoses(const std::vector<Pose>& robots) const {
    if (robots.size() != members_.size())
      throw std::invalid_argument("ExplorerCore: " + std::to_string(robots.size()) +
                                  " poses for a team of " + std::to_string(members_.size()));
  }

  // Every robot's explorer hears of the change, from where that robot stands.
  void observe(const gvdx::CellBox& box, const std::vector<Pose>& robots, double time_s) {
    if (box.empty()) return;
    const gvdx::MapChange change{box, &changed_, false};
    for (std::size_t i = 0; i < members_.size(); ++i)
      members_[i].loop.observe(*map_, change, toCore(robots[i]), time_s, nullptr);
  }

  std::vector<Member> members_;
  std::vector<gvdx::Teammate> team_;  // scratch for poll()
  std::optional<gvdx::OccupancyGrid> map_;
  std::vector<std::size_t> changed_;
};

}  // namespace

std::vector<std::string> ExplorerCore::methods() {
  return gvdx::explorerNames();
}

std::unique_ptr<ExplorerCore> ExplorerCore::create(const Options& o) {
  return detail::makeExplorerCore(detail::makeConfig(o.config), o);
}

namespace detail {

std::unique_ptr<ExplorerCore> makeExplorerCore(
    const gvdx::RunConfig& config, std::vector<std::unique_ptr<gvdx::Explorer>> explorers) {
  return std::make_unique<CoreExplorer>(config, std::move(explorers));
}

std::unique_ptr<ExplorerCore> makeExplorerCore(const gvdx::RunConfig& config,
                                               const ExplorerCore::Options& o) {
  return translateErrors("explorer", [&] {
    // Robot i's seed as gvdx::Simulation gives it, so that the first is a robot alone's.
    std::vector<std::unique_ptr<gvdx::Explorer>> explorers;
    for (int i = 0; i < config.sim.robots; ++i)
      explorers.push_back(gvdx::makeExplorer(o.method, config.explorer, config.footprint(),
                                             o.seed + std::uint64_t(i) * 7919u));
    return makeExplorerCore(config, std::move(explorers));
  });
}

std::unique_ptr<ExplorerCore> makeExplorerCore(const gvdx::RunConfig& config,
                                               std::unique_ptr<gvdx::Explorer> explorer) {
  std::vector<std::unique_ptr<gvdx::Explorer>> explorers;
  explorers.push_back(std::move(explorer));
  return makeExplorerCore(config, std::move(explorers));
}

}  // namespace detail

}  // namespace gvdx_ros
