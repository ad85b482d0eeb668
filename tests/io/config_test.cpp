#include "gvdx/io/config.h"

#include <gtest/gtest.h>

#include "gvdx/common/error.h"
#include "gvdx/config/run_config.h"

namespace gvdx {
namespace {

struct Inner {
  double rate_hz = 15.0;
  int beams = 811;
  void visit(OptionVisitor& v) {
    v.field("rate_hz", rate_hz, "scan rate", kPositive);
    v.field("beams", beams, "beam count", {1, 100000});
  }
};

struct Root final : Configurable {
  Inner laser;
  bool flag = false;
  std::string mode = "a";
  void visit(OptionVisitor& v) override {
    v.section("laser", laser, "the laser");
    v.field("flag", flag, "a flag");
    v.field("mode", mode, "a mode", {"a", "b"});
  }
};

TEST(Config, AppliesYamlValues) {
  Root r;
  applyConfigYaml(r, "laser:\n  rate_hz: 10\n  beams: 5\nflag: true\nmode: b\n", "test");
  EXPECT_EQ(r.laser.rate_hz, 10.0);
  EXPECT_EQ(r.laser.beams, 5);
  EXPECT_TRUE(r.flag);
  EXPECT_EQ(r.mode, "b");
}

TEST(Config, RejectsUnknownKeysNamingThem) {
  Root r;
  try {
    applyConfigYaml(r, "laser:\n  rate: 10\n", "cfg.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("laser.rate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cfg.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(applyConfigYaml(r, "nosuch: 1\n", "t"), InputError);
  EXPECT_THROW(applyConfigSetting(r, "no.such.key=1"), InputError);
}

TEST(Config, RejectsWrongTypesBoundsAndChoices) {
  Root r;
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  beams: 1.5\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  beams: 0\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  rate_hz: -1\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  rate_hz: .nan\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  rate_hz: [1, 2]\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "laser: 3\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "flag: maybe\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "mode: c\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "[1, 2]\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "a: [\n", "t"), InputError);
  EXPECT_EQ(r.laser.beams, 811);  // nothing applied from rejected input
}

// A key matches by its scalar text however the YAML spells it; a key that is not a scalar
// matches nothing and is reported as unknown.
TEST(Config, MatchesKeysByTheirScalarText) {
  Root r;
  applyConfigYaml(r, "\"laser\":\n  'beams': 7\n  !!str rate_hz: 3\n", "t");
  EXPECT_EQ(r.laser.beams, 7);
  EXPECT_EQ(r.laser.rate_hz, 3.0);
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  ? [beams]\n  : 8\n", "t"), InputError);
  EXPECT_THROW(applyConfigYaml(r, "laser:\n  Beams: 8\n", "t"), InputError);
  EXPECT_EQ(r.laser.beams, 7);
}

TEST(Config, SettingOverridesOneKey) {
  Root r;
  applyConfigSetting(r, "laser.beams=42");
  EXPECT_EQ(r.laser.beams, 42);
  applyConfigSetting(r, "flag=true");
  EXPECT_TRUE(r.flag);
  EXPECT_THROW(applyConfigSetting(r, "laser.beams"), InputError);
  EXPECT_THROW(applyConfigSetting(r, "=3"), InputError);
  EXPECT_THROW(applyConfigSetting(r, "laser..beams=3"), InputError);
  EXPECT_THROW(applyConfigSetting(r, "laser.beams="), InputError);
  EXPECT_THROW(applyConfigSetting(r, "laser=3"), InputError);
}

// The stuck rule's transits (docs/simulator.md): 0 turns the map-scaled wait off; a negative or
// absurd count is a bad input.
TEST(Config, StuckTransitsAreBounded) {
  RunConfig c;
  EXPECT_EQ(c.sim.stuck_transits, 2.0);
  applyConfigSetting(c, "sim.stuck_transits=0");
  EXPECT_EQ(c.sim.stuck_transits, 0.0);
  EXPECT_THROW(applyConfigSetting(c, "sim.stuck_transits=-1"), InputError);
  EXPECT_THROW(applyConfigSetting(c, "sim.stuck_transits=1001"), InputError);
}

// The enclosed-unknown rule (frontier/enclosed_unknown.h) of every method: off by default, a
// room-sized bound or a negative one is a bad input naming the key.
TEST(Config, TheEnclosedUnknownBoundIsBounded) {
  RunConfig c;
  applyConfigSetting(c, "explorer.gvd.classic.max_enclosed_unknown_m2=0.5");
  try {
    applyConfigSetting(c, "explorer.nearest.frontier.max_enclosed_unknown_m2=5");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_enclosed_unknown_m2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(applyConfigSetting(c, "explorer.mexplore.frontier.max_enclosed_unknown_m2=-1"),
               InputError);
}

// The tour matrix's threads: at least the deciding one, and no more than a machine has.
TEST(Config, TheThreadCountsAreBounded) {
  RunConfig c;
  applyConfigSetting(c, "explorer.gvd.global.matrix_threads=1");
  applyConfigSetting(c, "explorer.gvd.classic.search_threads=1");
  for (const char* bad :
       {"explorer.gvd.global.matrix_threads=0", "explorer.gvd.global.matrix_threads=65",
        "explorer.gvd.global.matrix_threads=two", "explorer.gvd.classic.search_threads=0",
        "explorer.gvd.classic.search_threads=3"}) {
    try {
      applyConfigSetting(c, bad);
      FAIL() << bad << ": no error";
    } catch (const InputError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      const std::string name = key.substr(key.rfind('.') + 1);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(Config, YamlOutputRoundTrips) {
  Root a;
  a.laser.rate_hz = 7.25;
  a.mode = "b";
  std::string text = configToYaml(a);
  Root b;
  applyConfigYaml(b, text, "roundtrip");
  EXPECT_EQ(b.laser.rate_hz, 7.25);
  EXPECT_EQ(b.mode, "b");
  EXPECT_EQ(configToJson(a), configToJson(b));
  EXPECT_EQ(configToJson(a)["laser"]["beams"], 811);
}

}  // namespace
}  // namespace gvdx
