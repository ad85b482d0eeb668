// ExplorerCore over gvdx::Explorer (C++20, no ROS headers): keeps the map the explorer sees,
// turns whole maps and updates into the MapChange the Explorer contract asks for.
#include <chrono>

#include "bridge_internal.h"
#include "gvdx/explore/registry.h"

namespace gvdx_ros {
namespace {

using detail::toCore;

class CoreExplorer final : public ExplorerCore {
 public:
  CoreExplorer(const gvdx::RunConfig& config, const Options& o)
      : config_(config),
        explorer_(gvdx::makeExplorer(o.method, config.explorer, config.footprint(), o.seed)) {}

  bool setMap(const Grid& grid, const Pose& robot, double time_s) override {
    const gvdx::GridGeometry g = detail::translateErrors("map", [&] {
      return gvdx::GridGeometry(grid.width, grid.height, grid.resolution,
                                {grid.origin_x, grid.origin_y});
    });
    if (grid.data.size() != g.cellCount()) throw BridgeInputError("map: data size mismatch");
    if (!map_ || !(map_->geometry() == g)) {
      map_.emplace(g);
      map_->data() = grid.data;
      const gvdx::MapChange change{gvdx::CellBox::of(g), nullptr, true};
      return explorer_->observe(*map_, change, toCore(robot), time_s, nullptr);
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
    return observe(box, robot, time_s);
  }

  bool updateMap(const Box& b, const std::vector<std::int8_t>& data, const Pose& robot,
                 double time_s) override {
    if (!map_) return false;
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
    return observe(box, robot, time_s);
  }

  bool hasMap() const override { return map_.has_value(); }

  double knownFraction() const override {
    if (!map_ || map_->data().empty()) return 0.0;
    std::size_t known = 0;
    for (auto v : map_->data()) known += std::size_t(v >= 0);
    return double(known) / double(map_->data().size());
  }

  Decision decide(const Pose& robot, double time_s, Reason reason, bool has_previous,
                  const Pose& previous_goal) override {
    Decision out;
    if (!map_) return out;
    static constexpr gvdx::DecisionReason kReasons[] = {
        gvdx::DecisionReason::kStart, gvdx::DecisionReason::kGoalReached,
        gvdx::DecisionReason::kGoalFailed, gvdx::DecisionReason::kRequested};
    gvdx::DecisionContext ctx{*map_, toCore(robot), time_s, kReasons[int(reason)], std::nullopt};
    if (has_previous) ctx.previous_goal = gvdx::Point2{previous_goal.x, previous_goal.y};
    const auto start = std::chrono::steady_clock::now();
    const gvdx::Decision d = explorer_->decide(ctx, nullptr);
    out.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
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
  bool observe(const gvdx::CellBox& box, const Pose& robot, double time_s) {
    if (box.empty()) return false;
    const gvdx::MapChange change{box, &changed_, false};
    return explorer_->observe(*map_, change, toCore(robot), time_s, nullptr);
  }

  gvdx::RunConfig config_;
  std::unique_ptr<gvdx::Explorer> explorer_;
  std::optional<gvdx::OccupancyGrid> map_;
  std::vector<std::size_t> changed_;
};

}  // namespace

std::vector<std::string> ExplorerCore::methods() {
  return gvdx::explorerNames();
}

std::unique_ptr<ExplorerCore> ExplorerCore::create(const Options& o) {
  const gvdx::RunConfig config = detail::makeConfig(o.config);
  return detail::translateErrors("explorer", [&]() -> std::unique_ptr<ExplorerCore> {
    return std::make_unique<CoreExplorer>(config, o);
  });
}

}  // namespace gvdx_ros
