// gvdx floorplan: writes a seeded random floor plan (src/gvdx/sim/floor_plan.h) as a map_server
// map, and prints its start pose for `gvdx explore --start`.

#include <cstdio>
#include <filesystem>

#include "cli_common.h"
#include "commands.h"
#include "gvdx/common/error.h"
#include "gvdx/io/cli_parse.h"
#include "gvdx/io/map_io.h"
#include "gvdx/sim/floor_plan.h"

namespace gvdx::cli {
namespace {

struct FloorPlanArgs {
  std::string style = "random", size, out;
  std::uint64_t seed = 1;
  double min_side_m = 10.0, max_side_m = 60.0;
};

}  // namespace

void addFloorPlanCommand(CLI::App& root, Action& action) {
  auto args = std::make_shared<FloorPlanArgs>();
  CLI::App* cmd =
      root.add_subcommand("floorplan", "write a random floor plan as a map (as gvdx soak makes)");
  cmd->add_option("--style", args->style,
                  "random | rooms | office | maze | hall | hospital | cave | lab | grid")
      ->capture_default_str();
  cmd->add_option("--size", args->size, "W,H in metres (default: random, as the soak draws)")
      ->type_name("W,H");
  cmd->add_option("--seed", args->seed, "generator seed")->capture_default_str();
  cmd->add_option("--min-side", args->min_side_m, "random size: smallest side [m]")
      ->capture_default_str();
  cmd->add_option("--max-side", args->max_side_m, "random size: largest side [m]")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "map YAML to write (the PGM goes beside it)")->required();
  cmd->callback([args, &action] {
    action = [args] {
      std::mt19937_64 rng(args->seed);
      if (!(args->min_side_m >= 4.0 && args->min_side_m <= args->max_side_m &&
            args->max_side_m <= 1000.0))
        throw InputError("--min-side/--max-side must satisfy 4 <= min <= max <= 1000");
      FloorPlanOptions o = randomFloorPlanOptions(rng, args->min_side_m, args->max_side_m);
      if (args->style == "hospital") {
        o = hospitalFloorPlanOptions(140.0, 60.0);
      } else if (args->style != "random") {
        bool found = false;
        std::string names = "random, hospital";
        for (FloorPlanStyle s : kFloorPlanStyles) {
          names += std::string(", ") + floorPlanStyleName(s);
          if (args->style == floorPlanStyleName(s)) {
            o.style = s;
            found = true;
          }
        }
        if (!found)
          throw InputError("--style '" + args->style + "' is not one of the styles (" + names +
                           ")");
      }
      if (!args->size.empty()) {
        const auto v = parseNumbers(args->size, 2, "--size");
        o.width_m = v[0];
        o.height_m = v[1];
      }
      const FloorPlan plan = generateFloorPlan(o, args->seed);
      // As --out of explore and bench: the folder is made when it does not exist yet.
      const std::filesystem::path folder = std::filesystem::path(args->out).parent_path();
      std::error_code ec;
      if (!folder.empty()) std::filesystem::create_directories(folder, ec);
      if (ec)
        throw InputError("--out: cannot create the folder " + folder.string() + ": " +
                         ec.message());
      saveMap(plan.grid, args->out);
      const std::string start = formatNumbers({plan.start.x, plan.start.y, plan.start.yaw});
      std::printf("%s %.1f x %.1f m, %d doors (%d narrow), %d clutter boxes; start %s\n",
                  floorPlanStyleName(o.style), o.width_m, o.height_m, plan.doors, plan.narrow_doors,
                  plan.clutter, start.c_str());
      return 0;
    };
  });
}

}  // namespace gvdx::cli
