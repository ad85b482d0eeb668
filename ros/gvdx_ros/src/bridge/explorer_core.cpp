// ExplorerCore over gvdx::Explorer and gvdx::DecisionLoop (C++20, no ROS headers): keeps the
// map the explorer sees, turns whole maps and updates into the MapChange the Explorer contract
// asks for, and lets the core's decision loop say when to decide.
#include "bridge_internal.h"
#include "gvdx/explore/decision_loop.h"
#include "gvdx/explore/registry.h"

namespace gvdx_ros {
namespace {

using detail::toCore;

class CoreExplorer final : public ExplorerCore {
 public:
  CoreExplorer(const gvdx::RunConfig& config, std::unique_ptr<gvdx::Explorer> explorer)
      : explorer_(std::move(explorer)), loop_(*explorer_, config.loop), progress_(config.loop) {}

  void setMap(const Grid& grid, const Pose& robot, double time_s) override {
    const gvdx::GridGeometry g = detail::translateErrors("map", [&] {
      return gvdx::GridGeometry(grid.width, grid.height, grid.resolution,
                                {grid.origin_x, grid.origin_y});
    });
    if (grid.data.size() != g.cellCount()) throw BridgeInputError("map: data size mismatch");
    if (!map_ || !(map_->geometry() == g)) {
      map_.emplace(g);
      map_->data() = grid.data;
      const gvdx::MapChange change{gvdx::CellBox::of(g), nullptr, true};
      loop_.observe(*map_, change, toCore(robot), time_s, nullptr);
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
    observe(box, robot, time_s);
  }

  void updateMap(const Box& b, const std::vector<std::int8_t>& data, const Pose& robot,
                 double time_s) override {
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
    observe(box, robot, time_s);
  }

  bool hasMap() const override { return map_.has_value(); }

  double knownFraction() const override {
    if (!map_ || map_->data().empty()) return 0.0;
    std::size_t known = 0;
    for (auto v : map_->data()) known += std::size_t(v >= 0);
    return double(known) / double(map_->data().size());
  }

  void start(double time_s) override { loop_.start(time_s); }
  bool warmingUp(double time_s) const override { return loop_.warmingUp(time_s); }
  void request() override { loop_.request(); }
  void goalEnded(Outcome outcome) override {
    static constexpr gvdx::GoalOutcome kOutcomes[] = {
        gvdx::GoalOutcome::kReached, gvdx::GoalOutcome::kFailed, gvdx::GoalOutcome::kPreempted};
    loop_.goalEnded(kOutcomes[int(outcome)]);
  }

  std::optional<Decision> poll(const Pose& robot, double time_s) override {
    if (!map_) return std::nullopt;
    const auto polled = loop_.poll(*map_, toCore(robot), time_s, nullptr);
    if (!polled) return std::nullopt;
    const gvdx::Decision& d = polled->decision;
    Decision out;
    out.wall_ms = polled->wall_ms;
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

  void watchProgress(const Pose& goal, const Pose& robot, double time_s) override {
    progress_.start({goal.x, goal.y}, {robot.x, robot.y}, time_s);
  }
  void restartProgressClock(double time_s) override { progress_.restartClock(time_s); }
  bool progressStalled(const Pose& robot, double time_s) override {
    return progress_.stalled({robot.x, robot.y}, time_s);
  }
  double progressTimeout() const override { return progress_.timeout_s(); }

  Picture picture() const override {
    Picture p;
    const gvdx::ExplorerPicture e = explorer_->picture();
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
  void observe(const gvdx::CellBox& box, const Pose& robot, double time_s) {
    if (box.empty()) return;
    const gvdx::MapChange change{box, &changed_, false};
    loop_.observe(*map_, change, toCore(robot), time_s, nullptr);
  }

  std::unique_ptr<gvdx::Explorer> explorer_;
  gvdx::DecisionLoop loop_;
  gvdx::GoalProgressWatch progress_;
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

std::unique_ptr<ExplorerCore> makeExplorerCore(const gvdx::RunConfig& config,
                                               const ExplorerCore::Options& o) {
  return translateErrors("explorer", [&] {
    return makeExplorerCore(
        config, gvdx::makeExplorer(o.method, config.explorer, config.footprint(), o.seed));
  });
}

std::unique_ptr<ExplorerCore> makeExplorerCore(const gvdx::RunConfig& config,
                                               std::unique_ptr<gvdx::Explorer> explorer) {
  return std::make_unique<CoreExplorer>(config, std::move(explorer));
}

}  // namespace detail

}  // namespace gvdx_ros
