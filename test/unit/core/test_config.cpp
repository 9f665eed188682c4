#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hairl/core/config.h"
#include "hairl/nn/policy.h"
#include "hairl/rl/ppo.h"

namespace hairl {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ReadsKnownKeysAndKeepsDefaults) {
  PolicyConfig policy;
  read_config(Config::from_string("options: 3\nactor_hidden: [32, 16]\n"),
              policy);
  EXPECT_EQ(policy.options, 3);
  EXPECT_EQ(policy.actor_hidden, (std::vector<int>{32, 16}));
  EXPECT_EQ(policy.embedding, 40);  // default kept
}

TEST(Config, RefusesUnknownKeysWrongTypesAndBadValues) {
  PolicyConfig policy;
  EXPECT_NE(message_of([&] {
              read_config(Config::from_string("optoins: 3", "test.yaml"),
                          policy);
            }).find("test.yaml: unknown setting(s) optoins"),
            std::string::npos);
  // A key given twice (yaml-cpp would keep the first one silently).
  EXPECT_NE(message_of([&] {
              read_config(Config::from_string("options: 3\noptions: 5", "t"),
                          policy);
            }).find("t: options is set twice"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              read_config(Config::from_string("options: many", "t"), policy);
            }).find("options is 'many'; expected an integer"),
            std::string::npos);
  EXPECT_NE(
      message_of([&] {
        read_config(Config::from_string("kind: tree", "t"), policy);
      }).find("kind is 'tree'; expected 'option', 'flat' or 'antpush_expert'"),
      std::string::npos);
  PpoConfig ppo;
  EXPECT_NE(message_of([&] {
              read_config(Config::from_string("lr_schedule: cosine", "t"), ppo);
            }).find("lr_schedule is 'cosine'"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              Config::from_string("a: [1, 2", "bad.yaml");
            }).find("bad.yaml is not valid YAML"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              Config::from_file("/nonexistent.yaml");
            }).find("cannot read configuration file '/nonexistent.yaml'"),
            std::string::npos);
}

// A file that names a base takes the base's settings, sections merged key
// by key, under its own; a missing base, a cycle and a key set twice are
// refused by name.
TEST(Config, AFileStartsFromItsBase) {
  const std::string dir = ::testing::TempDir() + "/hairl_config_base";
  std::filesystem::create_directories(dir);
  const auto write = [&dir](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  write("base.yaml",
        "options: 3\nembedding: 12\nsub: &shared\n  a: 1\n  b: 2\n"
        "twin: *shared\n");
  const std::string over =
      write("over.yaml", "base: base.yaml\nembedding: 7\nsub:\n  b: 5\n");
  const Config config = Config::from_file(over);
  EXPECT_EQ(config.origin(), over);
  EXPECT_FALSE(config.has("base"));
  int options = 0, embedding = 0, a = 0, b = 0, twin_b = 0;
  config.read("options", options);
  config.read("embedding", embedding);
  config.section("sub").read("a", a);
  config.section("sub").read("b", b);
  config.section("twin").read("b", twin_b);
  EXPECT_EQ(options, 3);
  EXPECT_EQ(embedding, 7);
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 5);
  EXPECT_EQ(twin_b, 2);  // an alias of the changed section keeps the base's
  // A chain: base of a base.
  int chained = 0;
  Config::from_file(write("chain.yaml", "base: over.yaml\n"))
      .read("embedding", chained);
  EXPECT_EQ(chained, 7);

  EXPECT_NE(message_of([&] {
              Config::from_file(write("lost.yaml", "base: missing.yaml\n"));
            })
                .find("lost.yaml: base 'missing.yaml' (" + dir +
                      "/missing.yaml) cannot be read"),
            std::string::npos);
  write("ping.yaml", "base: pong.yaml\n");
  write("pong.yaml", "base: ping.yaml\n");
  EXPECT_NE(message_of([&] {
              Config::from_file(dir + "/ping.yaml");
            }).find("pong.yaml: base 'ping.yaml' makes a cycle"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              Config::from_file(write("list.yaml", "base: [a, b]\n"));
            }).find("base must name a configuration file"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              Config::from_file(write("twice.yaml",
                                      "base: base.yaml\noptions: 1\n"
                                      "options: 2\n"));
            }).find("twice.yaml: options is set twice"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              Config::from_file(write("two_bases.yaml",
                                      "base: base.yaml\nbase: over.yaml\n"));
            }).find("two_bases.yaml: base is set twice"),
            std::string::npos);
}

TEST(Config, YamlRoundTripIsExact) {
  PolicyConfig policy;
  policy.kind = PolicyKind::kFlat;
  policy.dropout = 0.1;
  policy.critic_hidden = {7, 9};
  PolicyConfig back;
  read_config(Config::from_string(config_to_yaml(policy)), back);
  EXPECT_EQ(config_to_yaml(back), config_to_yaml(policy));
  EXPECT_EQ(back.dropout, 0.1);
  EXPECT_EQ(back.critic_hidden, (std::vector<int>{7, 9}));
}

}  // namespace
}  // namespace hairl
