// The demonstration-bag tests' fixture: a temporary folder, bags written
// message by message at chosen bag times, and lockstep episodes whose values
// encode (episode, step). No ROS master needed.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <functional>
#include <string>
#include <vector>

#include "hairl/ros/demo_bag.h"

namespace hairl::test {

constexpr int kObs = 11, kAct = 3;

// One message to write, at a bag time.
struct Entry {
  double time;
  std::function<void(DemoBagWriter&, const ros::Time&)> write;
};

class DemoBagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "hairl_bags_" + std::to_string(::getpid());
    ::mkdir(dir_.c_str(), 0755);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  static DemoInfo info(const std::string& task = "hopper") {
    DemoInfo i;
    i.task = task;
    i.observation_dim = kObs;
    i.action_dim = kAct;
    i.dt = 0.008;
    return i;
  }
  // Messages of one lockstep episode of `length` steps; values encode
  // (episode, step) so the test can check where each row came from.
  static std::vector<Entry> episode(uint64_t id, int length, double start,
                                    int option = -1, bool end = true) {
    std::vector<Entry> out;
    for (int t = 0; t <= length; ++t) {
      Observation o;
      o.header.stamp = ros::Time(start + t * 0.01);
      o.episode = id;
      o.step = t;
      o.reward = t == 0 ? 0.0 : 1.0;
      o.observation.assign(kObs, id * 1000.0 + t);
      o.terminated = end && t == length;
      const double time = start + t * 0.01;
      out.push_back({time, [o](DemoBagWriter& w, const ros::Time& at) {
                       w.write(at, o);
                     }});
      if (t < length) {
        Action a;
        a.header.stamp = o.header.stamp;
        a.action.assign(kAct, -(id * 1000.0 + t));
        a.option = option;
        out.push_back(
            {time + 0.001,
             [a](DemoBagWriter& w, const ros::Time& at) { w.write(at, a); }});
      }
    }
    return out;
  }
  void write_bag(const std::string& name, std::vector<Entry> entries,
                 bool with_info = true, bool close = true) {
    DemoBagWriter writer(path(name));
    if (with_info) writer.write(ros::Time(0.5), info());
    for (const auto& e : entries) e.write(writer, ros::Time(e.time));
    if (close) writer.close();
  }
  std::string load_error(const std::vector<std::string>& bags,
                         const std::string& task = "") {
    try {
      load_demo_bags(bags, task);
    } catch (const DemoBagError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string dir_;
};

inline std::vector<Entry> join(std::vector<std::vector<Entry>> parts) {
  std::vector<Entry> all;
  for (auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

}  // namespace hairl::test
