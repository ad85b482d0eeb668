#include "gvdx/io/environments.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

namespace fs = std::filesystem;

const std::string kMapsDir = std::string(GVDX_SOURCE_DIR) + "/maps";

// Expects an InputError whose message contains every one of `parts`.
template <class F>
void expectInputError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg << " / " << p;
  }
}

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("gvdx-envs-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
    std::ofstream(path_ / "a.yaml") << "image: a.pgm\n";
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str() const { return path_.string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
  }

 private:
  fs::path path_;
};

const char* kGoodEntry =
    "- {name: a, map: a.yaml, start: [1, 2, 0.5], size: [3, 4], description: \"x\"}\n";

TEST(Environments, ListsTheBuiltInEnvironmentsInOrder) {
  const auto envs = loadEnvironmentList(kMapsDir);
  const std::vector<std::string> expected{"env-1", "env-2", "env-3", "env-4",
                                          "env-5", "env-6", "env-a", "env-b"};
  ASSERT_EQ(envs.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(envs[i].name, expected[i]);
  EXPECT_EQ(envs.front().name, "env-1");  // the default environment
}

TEST(Environments, SizesMatchThePaper) {
  const auto envs = loadEnvironmentList(kMapsDir);
  const struct {
    const char* name;
    double w, h;
  } paper[] = {{"env-1", 10, 10}, {"env-2", 10, 10}, {"env-3", 10, 10},  {"env-4", 10, 10},
               {"env-5", 16, 16}, {"env-6", 30, 30}, {"env-a", 4.4, 21}, {"env-b", 18.3, 13}};
  for (const auto& p : paper) {
    const auto& e = findEnvironment(envs, p.name);
    EXPECT_NEAR(e.width_m, p.w, 0.1) << p.name;
    EXPECT_NEAR(e.height_m, p.h, 0.1) << p.name;
  }
}

TEST(Environments, MapFilesExistAndStartsLieInside) {
  for (const auto& e : loadEnvironmentList(kMapsDir)) {
    EXPECT_TRUE(fs::path(e.map_file).is_absolute()) << e.map_file;
    EXPECT_TRUE(fs::is_regular_file(e.map_file)) << e.map_file;
    // the image next to the YAML, named after the environment
    EXPECT_TRUE(fs::is_regular_file(fs::path(e.map_file).replace_extension(".pgm"))) << e.name;
    EXPECT_FALSE(e.description.empty()) << e.name;
    EXPECT_GT(e.start.x, 0.5) << e.name;
    EXPECT_GT(e.start.y, 0.5) << e.name;
    EXPECT_LT(e.start.x, e.width_m - 0.5) << e.name;
    EXPECT_LT(e.start.y, e.height_m - 0.5) << e.name;
    EXPECT_TRUE(std::isfinite(e.start.yaw)) << e.name;
  }
}

TEST(Environments, MapImagesHaveTheListedSize) {
  // P5 header "P5\nW H\n255\n" at 0.1 m/cell, as generate_envs.py writes it
  for (const auto& e : loadEnvironmentList(kMapsDir)) {
    std::ifstream in(fs::path(e.map_file).replace_extension(".pgm"), std::ios::binary);
    std::string magic;
    int w = 0, h = 0, maxval = 0;
    in >> magic >> w >> h >> maxval;
    EXPECT_EQ(magic, "P5") << e.name;
    EXPECT_EQ(maxval, 255) << e.name;
    EXPECT_EQ(w, int(std::lround(e.width_m / 0.1))) << e.name;
    EXPECT_EQ(h, int(std::lround(e.height_m / 0.1))) << e.name;
  }
}

TEST(Environments, UnknownNameListsTheKnownOnes) {
  const auto envs = loadEnvironmentList(kMapsDir);
  expectInputError([&] { findEnvironment(envs, "env-7"); },
                   {"unknown environment 'env-7'", "env-1", "env-b"});
  expectInputError([&] { findEnvironment({}, "x"); }, {"unknown environment 'x'", "none"});
}

TEST(Environments, ParsesAGoodEntryAndResolvesTheMapPath) {
  TempDir dir;
  const auto envs = parseEnvironmentList(kGoodEntry, "test.yaml", dir.str());
  ASSERT_EQ(envs.size(), 1u);
  EXPECT_EQ(envs[0].name, "a");
  EXPECT_EQ(envs[0].start, (Pose2{1, 2, 0.5}));
  EXPECT_EQ(envs[0].width_m, 3.0);
  EXPECT_EQ(envs[0].height_m, 4.0);
  EXPECT_EQ(envs[0].description, "x");
  EXPECT_TRUE(fs::equivalent(envs[0].map_file, fs::path(dir.str()) / "a.yaml"));
}

TEST(Environments, MissingFileIsAnInputErrorNamingIt) {
  expectInputError([] { loadEnvironmentList("/nonexistent/gvdx/maps"); },
                   {"/nonexistent/gvdx/maps/envs.yaml", "cannot open"});
}

TEST(Environments, MalformedListsAreInputErrors) {
  TempDir dir;
  const std::string d = dir.str();
  auto bad = [&](const std::string& text, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(text);
    expectInputError([&] { parseEnvironmentList(text, "envs.yaml", d); }, parts);
  };
  bad("- {name: a, map: [", {"envs.yaml", "not valid YAML"});
  bad("name: a\n", {"envs.yaml", "must be a list"});
  bad("", {"envs.yaml", "must be a list"});
  bad("[]", {"envs.yaml", "empty"});
  bad("- 3\n", {"entry 1", "must be a mapping"});
  bad("- {map: a.yaml, start: [1, 2, 0], size: [3, 4]}\n", {"entry 1", "missing key 'name'"});
  bad("- {name: a, start: [1, 2, 0], size: [3, 4]}\n", {"entry 1 (a)", "missing key 'map'"});
  bad("- {name: a, map: a.yaml, size: [3, 4]}\n", {"(a)", "missing key 'start'"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0]}\n", {"(a)", "missing key 'size'"});
  bad("- {name: a, map: a.yaml, start: [1, 2], size: [3, 4]}\n", {"'start'", "3 numbers"});
  bad("- {name: a, map: a.yaml, start: 1, size: [3, 4]}\n", {"'start'", "3 numbers"});
  bad("- {name: a, map: a.yaml, start: [1, x, 0], size: [3, 4]}\n", {"'start'", "'x'"});
  bad("- {name: a, map: a.yaml, start: [1, .nan, 0], size: [3, 4]}\n", {"'start'", "finite"});
  bad("- {name: a, map: a.yaml, start: [.inf, 1, 0], size: [3, 4]}\n", {"'start'", "finite"});
  bad("- {name: a, map: a.yaml, start: [1, [2], 0], size: [3, 4]}\n", {"'start'"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0], size: [0, 4]}\n", {"'size'", "positive"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0], size: [3, 4], colour: red}\n",
      {"(a)", "unknown key 'colour'"});
  bad("- {name: [a], map: a.yaml, start: [1, 2, 0], size: [3, 4]}\n", {"'name'", "string"});
  bad("- {name: a, map: b.yaml, start: [1, 2, 0], size: [3, 4]}\n", {"b.yaml", "does not exist"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0], size: [3, 4], description: [x]}\n",
      {"'description'", "string"});
  bad(std::string(kGoodEntry) + kGoodEntry, {"entry 2 (a)", "duplicate name 'a'"});
}

TEST(Environments, LoadReportsTheFilePathOfAMalformedList) {
  TempDir dir;
  dir.write("envs.yaml", "- {name: a, map: a.yaml, start: [1, 2, 0], size: [3, 4], extra: 1}\n");
  expectInputError([&] { loadEnvironmentList(dir.str()); },
                   {(fs::path(dir.str()) / "envs.yaml").string(), "unknown key 'extra'"});
}

TEST(Environments, AMapListGivesEachMapItsStartAndConfigurationAndMayLeaveOutTheSize) {
  TempDir dir;
  dir.write("robot.yaml", "robot:\n  radius_m: 0.1\n");
  dir.write("maps.yaml",
            "- {name: a, map: a.yaml, start: [1, 2, 0.5], config: robot.yaml}\n"
            "- {name: b, map: a.yaml, start: [3, 4, 0], size: [5, 6]}\n");
  const auto maps = loadMapList((fs::path(dir.str()) / "maps.yaml").string());
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].config_file, (fs::path(dir.str()) / "robot.yaml").string());
  EXPECT_EQ(maps[0].start.y, 2.0);
  EXPECT_EQ(maps[0].width_m, 0.0);  // left to the map
  EXPECT_EQ(maps[1].config_file, "");
  EXPECT_EQ(maps[1].width_m, 5.0);
}

TEST(Environments, MalformedMapListsAreInputErrorsAndTheRegistryTakesNoConfig) {
  TempDir dir;
  const std::string d = dir.str();
  auto bad = [&](const std::string& text, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(text);
    expectInputError([&] { parseMapList(text, "list.yaml", d); }, parts);
  };
  bad("[]", {"list.yaml", "list of maps is empty"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0], config: none.yaml}\n",
      {"(a)", "none.yaml", "does not exist"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0], config: [x]}\n", {"'config'", "string"});
  bad("- {name: a, map: a.yaml}\n", {"(a)", "missing key 'start'"});
  bad("- {name: a, map: a.yaml, start: [1, 2, 0], robot: x}\n", {"unknown key 'robot'", "config"});
  expectInputError(
      [&] {
        parseEnvironmentList(
            "- {name: a, map: a.yaml, start: [1, 2, 0], size: [3, 4], config: x}\n", "envs.yaml",
            d);
      },
      {"unknown key 'config'"});
}

TEST(Environments, TheShippedListOfRealBuildingsLoadsEveryMapWithItsRobot) {
  const auto maps = loadMapList(kMapsDir + "/lists/buildings.yaml");
  ASSERT_EQ(maps.size(), 8u);
  int burger = 0;
  for (const auto& m : maps) {
    EXPECT_TRUE(fs::is_regular_file(m.map_file)) << m.map_file;
    burger += m.config_file.find("turtlebot3_burger.yaml") != std::string::npos;
  }
  EXPECT_EQ(burger, 3);  // the TurtleBot3 worlds, with the robot they were made for
  EXPECT_EQ(maps.back().name, "willow");
}

TEST(Environments, DefaultMapsDirectoryHoldsTheList) {
  EXPECT_TRUE(fs::is_regular_file(fs::path(defaultMapsDirectory()) / "envs.yaml"));
}

}  // namespace
}  // namespace gvdx
