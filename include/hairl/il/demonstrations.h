// Expert demonstrations: whole episodes of observations and actions, with
// option labels when the demonstrator annotated them. ROS-free: bags are
// read into this type by hairl/ros/demo_bag.h.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hairl {

using DemoMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct DemoEpisode {
  DemoMatrix observations;   // (T, D): the states acted in, s_0 .. s_{T-1}
  DemoMatrix actions;        // (T, A)
  std::vector<int> options;  // T labels, or empty when unannotated
  Eigen::VectorXd rewards;   // T rewards, or empty when not recorded
  bool terminated = false;   // false: cut by the time limit (or unknown)
  std::string source;        // "file.bag#episode 3", for messages

  int length() const { return static_cast<int>(observations.rows()); }
  double total_reward() const { return rewards.sum(); }
};

struct Demonstrations {
  std::string task;
  int observation_size = 0;
  int action_size = 0;
  std::vector<DemoEpisode> episodes;

  size_t steps() const;
  // Every episode carries option labels: the E-step can be skipped.
  bool annotated() const;
  // Fraction of steps with option labels.
  double label_coverage() const;
  // Appends `other`; throws std::invalid_argument when task or sizes differ.
  void append(Demonstrations other);
};

}  // namespace hairl
