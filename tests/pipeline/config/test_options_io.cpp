// The sessions' options as data: what run.json's "config" holds reads back to the same
// options (the run repeats), a config file sets only what it names, and a bad file is bad
// input with its line.
#include <gtest/gtest.h>

#include "activemap/pipeline/options_io.hpp"
#include "common/temp_dir.hpp"

namespace activemap::pipeline {
namespace {

TEST(OptionsIo, ExplorationOptionsRoundTripThroughTheirJson) {
  ExplorationOptions o;
  o.strategy = "coverage";
  o.seed = 12345678901234ull;
  o.steps = 3;
  o.frame_spacing_m = 0.05;
  o.follow_leads = true;
  o.collision_margin_m = 0.03;
  const nlohmann::json j = to_json(o);
  EXPECT_EQ(j["strategy"], "coverage");
  EXPECT_EQ(j["seed"].get<uint64_t>(), 12345678901234ull);
  ExplorationOptions back;
  const Status st = apply_yaml(YAML::Load(j.dump()), "run.json", &back);
  ASSERT_TRUE(st.ok()) << st.why();
  EXPECT_EQ(to_json(back), j);
}

TEST(OptionsIo, MappingOptionsKeepAnUnsetUpAndASetOne) {
  MappingOptions m;
  EXPECT_TRUE(to_json(m)["up_world"].is_null());
  m.map.up_world = Eigen::Vector3d::UnitZ();
  m.map_every = 20;
  MappingOptions back;
  ASSERT_TRUE(apply_yaml(YAML::Load(to_json(m).dump()), "x", &back).ok());
  ASSERT_TRUE(back.map.up_world);
  EXPECT_EQ(*back.map.up_world, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(back.map_every, 20);
  ASSERT_TRUE(apply_yaml(YAML::Load("up_world: null"), "x", &back).ok());
  EXPECT_FALSE(back.map.up_world);
}

TEST(OptionsIo, AConfigSetsOnlyTheFieldsItNames) {
  ExplorationOptions o;
  o.steps = 7;
  ASSERT_TRUE(apply_yaml(YAML::Load("strategy: random\nrandom_views: 4\n"), "c.yaml", &o).ok());
  EXPECT_EQ(o.strategy, "random");
  EXPECT_EQ(o.random_views, 4);
  EXPECT_EQ(o.steps, 7);
}

TEST(OptionsIo, UnknownKeysWrongTypesAndInvalidValuesAreBadInputWithTheirLine) {
  ExplorationOptions o;
  const Status unknown = apply_yaml(YAML::Load("steps: 3\nstrategi: object\n"), "c.yaml", &o);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.kind(), ErrorKind::kBadInput);
  EXPECT_NE(unknown.why().find("c.yaml:2: strategi: unknown key"), std::string::npos) << unknown.why();
  EXPECT_NE(unknown.why().find("strategy"), std::string::npos) << "lists the known keys";
  EXPECT_EQ(o.steps, ExplorationOptions{}.steps) << "unchanged when the mapping does not read";
  const Status type = apply_yaml(YAML::Load("strategy: object\nsteps: many\n"), "c.yaml", &o);
  EXPECT_NE(type.why().find("c.yaml:2: steps: expected an integer"), std::string::npos) << type.why();
  const Status negative = apply_yaml(YAML::Load("seed: -1\n"), "c.yaml", &o);
  EXPECT_NE(negative.why().find("seed: expected an integer >= 0"), std::string::npos) << negative.why();
  const Status nan = apply_yaml(YAML::Load("frame_spacing_m: .nan\n"), "c.yaml", &o);
  EXPECT_NE(nan.why().find("finite"), std::string::npos) << nan.why();
  const Status invalid = apply_yaml(YAML::Load("strategy: greedy\n"), "c.yaml", &o);
  EXPECT_NE(invalid.why().find("unknown strategy 'greedy'"), std::string::npos) << invalid.why();
  EXPECT_FALSE(apply_yaml(YAML::Load("[1, 2]"), "c.yaml", &o).ok());
}

TEST(OptionsIo, ARunJsonGivesItsConfigAndAnythingElseIsRefused) {
  activemap::testing::TempDir d;
  const auto run = d.write("run.json", R"({"command": "explore", "argv": ["activemap"], "config": {"scene": "s.yaml"}})");
  auto c = load_config_file(run.string());
  ASSERT_TRUE(c) << c.why();
  EXPECT_EQ((*c)["scene"].as<std::string>(), "s.yaml");
  const auto old = d.write("old.json", R"({"command": "explore", "argv": ["activemap"]})");
  EXPECT_NE(load_config_file(old.string()).why().find("without a \"config\""), std::string::npos);
  const auto yaml = d.write("c.yaml", "scene: a.yaml\nexploration:\n  steps: 2\n");
  EXPECT_TRUE(load_config_file(yaml.string()));
  const auto broken = d.write("b.yaml", "scene: [unclosed\n");
  auto b = load_config_file(broken.string());
  ASSERT_FALSE(b);
  EXPECT_NE(b.why().find("b.yaml:"), std::string::npos) << b.why();
  EXPECT_FALSE(load_config_file((d.path() / "missing.yaml").string()));
  EXPECT_FALSE(load_config_file(d.path().string())) << "a folder is not a config file";
}

}  // namespace
}  // namespace activemap::pipeline
