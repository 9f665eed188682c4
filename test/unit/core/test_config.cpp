#include <gtest/gtest.h>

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
