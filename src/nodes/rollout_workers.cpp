#include "rollout_workers.h"

#include <hairl/RolloutJob.h>
#include <ros/master.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "hairl/core/text.h"

namespace hairl {

namespace {
constexpr const char* kService = "/rollout_job";

// What the calls share with the dispatcher; a call that outlives the
// timeout finds `open` false and drops its result.
struct Round {
  std::mutex mutex;
  std::condition_variable done;
  std::vector<std::optional<SliceJobResult>> results;
  int pending = 0;
  bool open = true;
};

std::optional<SliceJobResult> call(const std::string& service,
                                   const SliceJob& job) {
  hairl::RolloutJob srv;
  srv.request.version = job.version;
  srv.request.task = job.task;
  srv.request.first_env = static_cast<uint32_t>(job.first_env);
  srv.request.envs = static_cast<uint32_t>(job.envs);
  srv.request.steps = static_cast<uint32_t>(job.steps);
  srv.request.clip_actions = job.clip_actions;
  srv.request.argmax_envs = static_cast<uint32_t>(job.argmax_envs);
  srv.request.slice_state.assign(job.slice_state.begin(),
                                 job.slice_state.end());
  srv.request.policy.assign(job.policy.begin(), job.policy.end());
  if (!ros::service::call(service, srv)) {
    ROS_WARN(
        "trainer_node: rollout worker %s did not answer; its slice "
        "(environments from %d) runs here, and it gets no more until it "
        "registers again",
        service.c_str(), job.first_env);
    return std::nullopt;
  }
  if (!srv.response.success) {
    ROS_WARN("trainer_node: rollout worker %s refused a slice: %s",
             service.c_str(), srv.response.message.c_str());
    return std::nullopt;
  }
  SliceJobResult result;
  result.rollout.assign(srv.response.rollout.begin(),
                        srv.response.rollout.end());
  result.slice_state.assign(srv.response.slice_state.begin(),
                            srv.response.slice_state.end());
  return result;
}
}  // namespace

RosSliceDispatcher::RosSliceDispatcher(double timeout_seconds)
    : timeout_(timeout_seconds) {}

namespace {
// The address the master has for `service` ("" when it has none).
std::string address_of(const std::string& service) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = service;
  if (!ros::master::execute("lookupService", args, result, payload, false)) {
    return "";
  }
  return payload.getType() == XmlRpc::XmlRpcValue::TypeString
             ? static_cast<std::string>(payload)
             : "";
}
}  // namespace

void RosSliceDispatcher::Failures::mark(const std::string& service) {
  const std::string now = address_of(service);
  std::lock_guard<std::mutex> lock(mutex);
  address[service] = now;
}

std::vector<std::string> RosSliceDispatcher::workers() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  std::vector<std::string> found;
  if (!ros::master::execute("getSystemState", args, result, payload, false)) {
    return found;
  }
  XmlRpc::XmlRpcValue& services = payload[2];
  std::lock_guard<std::mutex> lock(failures_->mutex);
  for (int i = 0; i < services.size(); ++i) {
    const std::string name = services[i][0];
    if (name == kService || !ends_with(name, kService)) continue;
    const auto failed = failures_->address.find(name);
    if (failed != failures_->address.end()) {
      if (address_of(name) == failed->second) continue;
      failures_->address.erase(failed);
    }
    found.push_back(name);
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<std::optional<SliceJobResult>> RosSliceDispatcher::run(
    const std::vector<SliceJob>& jobs) {
  const std::vector<std::string> names = workers();
  if (names.empty()) return {};
  auto round = std::make_shared<Round>();
  round->results.resize(jobs.size());
  // Worker w takes jobs w, w + W, ...: one at a time each, side by side.
  const int count = static_cast<int>(std::min(names.size(), jobs.size()));
  round->pending = count;
  for (int w = 0; w < count; ++w) {
    std::vector<std::pair<size_t, SliceJob>> mine;
    for (size_t j = w; j < jobs.size(); j += count)
      mine.emplace_back(j, jobs[j]);
    std::thread([round, failures = failures_, service = names[w],
                 mine = std::move(mine)] {
      for (const auto& [index, job] : mine) {
        std::optional<SliceJobResult> result = call(service, job);
        if (!result) failures->mark(service);
        std::lock_guard<std::mutex> lock(round->mutex);
        if (!round->open || !result) break;  // its other slices: here
        round->results[index] = std::move(result);
      }
      std::lock_guard<std::mutex> lock(round->mutex);
      if (--round->pending == 0) round->done.notify_all();
    }).detach();
  }
  std::unique_lock<std::mutex> lock(round->mutex);
  if (!round->done.wait_for(lock, std::chrono::duration<double>(timeout_),
                            [&] { return round->pending == 0; })) {
    // A stalled worker gets no more slices until it registers again.
    std::vector<std::string> stalled;
    for (size_t j = 0; j < jobs.size(); ++j) {
      const std::string& name = names[j % count];
      if (!round->results[j] &&
          std::find(stalled.begin(), stalled.end(), name) == stalled.end()) {
        stalled.push_back(name);
      }
    }
    round->open = false;
    lock.unlock();
    for (const std::string& name : stalled) {
      ROS_WARN(
          "trainer_node: rollout worker %s took longer than %.1f s; its "
          "unfinished slices run here, and it gets no more until it "
          "registers again",
          name.c_str(), timeout_);
      failures_->mark(name);
    }
    lock.lock();
  }
  round->open = false;
  return std::move(round->results);
}

}  // namespace hairl
