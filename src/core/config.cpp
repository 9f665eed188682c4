#include "hairl/core/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "hairl/core/thread_pool.h"

namespace hairl {

struct Config::Impl {
  YAML::Node node;
  std::string origin;
};

Config::Config() : impl_(std::make_shared<Impl>()) {}

Config Config::from_string(const std::string& text, const std::string& origin) {
  Config config;
  auto impl = std::make_shared<Impl>();
  impl->origin = origin;
  try {
    impl->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(origin + " is not valid YAML: " + e.what());
  }
  if (!impl->node.IsNull() && !impl->node.IsMap()) {
    throw std::invalid_argument(origin + " must be a YAML map of settings");
  }
  config.impl_ = impl;
  return config;
}

namespace {
YAML::Node load_map(const std::string& path) {
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument("cannot read configuration file '" + path +
                                "'");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + " is not valid YAML: " + e.what());
  }
  if (!node.IsNull() && !node.IsMap()) {
    throw std::invalid_argument(path + " must be a YAML map of settings");
  }
  return node;
}

// `over` on `base`: nested maps merge key by key, anything else replaces.
// A key twice in `over` is refused here, since the merge would hide it from
// check_keys. A replaced entry is removed first: assigning to it would
// change every YAML alias of it too.
YAML::Node merged(const YAML::Node& base, const YAML::Node& over,
                  const std::string& origin) {
  YAML::Node result = base.IsMap() ? YAML::Clone(base) : YAML::Node();
  std::vector<std::string> seen;
  for (const auto& entry : over) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      throw std::invalid_argument(origin + ": " + key +
                                  " is set twice; expected it once");
    }
    seen.push_back(key);
    const YAML::Node below = result[key];
    const YAML::Node value =
        below.IsMap() && entry.second.IsMap()
            ? merged(below, entry.second, origin + ": " + key)
            : YAML::Clone(entry.second);
    result.remove(key);
    result[key] = value;
  }
  return result;
}

// A file's settings over those of its `base` file, if it names one. `chain`
// holds the files that named this one (canonical paths), to refuse a cycle.
YAML::Node load_with_base(const std::string& path,
                          std::vector<std::string> chain) {
  YAML::Node node = load_map(path);
  if (!node.IsMap() || !node["base"].IsDefined()) return node;
  const YAML::Node base = node["base"];
  if (!base.IsScalar() || base.as<std::string>().empty()) {
    throw std::invalid_argument(path + ": base must name a configuration file");
  }
  const std::string name = base.as<std::string>();
  // operator/ keeps an absolute name as it is.
  const std::string base_path =
      (std::filesystem::path(path).parent_path() / name).string();
  if (!std::ifstream(base_path)) {
    throw std::invalid_argument(path + ": base '" + name + "' (" + base_path +
                                ") cannot be read");
  }
  chain.push_back(std::filesystem::canonical(path).string());
  const std::string canonical = std::filesystem::canonical(base_path).string();
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    std::string cycle;
    for (const auto& file : chain) cycle += file + " -> ";
    throw std::invalid_argument(path + ": base '" + name + "' makes a cycle (" +
                                cycle + canonical +
                                "); expected a chain of distinct files");
  }
  // The merge refuses a second base key like any key set twice.
  YAML::Node settings = merged(load_with_base(base_path, chain), node, path);
  settings.remove("base");
  return settings;
}
}  // namespace

Config Config::from_file(const std::string& path) {
  Config config;
  auto impl = std::make_shared<Impl>();
  impl->node = load_with_base(path, {});
  impl->origin = path;
  config.impl_ = impl;
  return config;
}

bool Config::has(const std::string& key) const {
  return impl_->node.IsMap() && impl_->node[key].IsDefined();
}

const std::string& Config::origin() const { return impl_->origin; }

Config Config::section(const std::string& key) const {
  Config child;
  auto impl = std::make_shared<Impl>();
  impl->origin = impl_->origin + ": " + key;
  if (has(key)) {
    impl->node = impl_->node[key];
    if (!impl->node.IsMap() && !impl->node.IsNull()) {
      throw std::invalid_argument(impl->origin + " must be a map of settings");
    }
  }
  child.impl_ = impl;
  return child;
}

namespace {
template <class T>
void read_scalar(const Config& config, const YAML::Node& root,
                 const std::string& key, T& value, const char* expected) {
  if (!root.IsMap() || !root[key].IsDefined()) return;
  const YAML::Node node = root[key];
  try {
    if (!node.IsScalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    value = node.as<T>();
  } catch (const YAML::Exception&) {
    std::ostringstream found;
    found << node;
    throw std::invalid_argument(config.origin() + ": " + key + " is '" +
                                found.str() + "'; expected " + expected);
  }
}
}  // namespace

void Config::read(const std::string& key, bool& value) const {
  read_scalar(*this, impl_->node, key, value, "true or false");
}
void Config::read(const std::string& key, int& value) const {
  read_scalar(*this, impl_->node, key, value, "an integer");
}
void Config::read(const std::string& key, uint64_t& value) const {
  read_scalar(*this, impl_->node, key, value, "a non-negative integer");
}
void Config::read(const std::string& key, double& value) const {
  read_scalar(*this, impl_->node, key, value, "a number");
}
void Config::read(const std::string& key, std::string& value) const {
  read_scalar(*this, impl_->node, key, value, "a string");
}
int ThreadCount::resolve() const {
  return is_auto() ? available_cores() : count;
}

ThreadCount ThreadCount::parse(const std::string& text,
                               const std::string& what) {
  constexpr int kMost = 4096;
  ThreadCount threads;
  if (text == "auto") return threads;
  size_t used = 0;
  int number = 0;
  try {
    number = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || number < 1 || number > kMost) {
    throw std::invalid_argument(
        what + " is '" + text +
        "'; expected auto or a positive integer up to " +
        std::to_string(kMost));
  }
  threads.count = number;
  return threads;
}

void Config::read(const std::string& key, ThreadCount& value) const {
  if (!has(key)) return;
  std::string text;
  read_scalar(*this, impl_->node, key, text, "auto or a positive integer");
  value = ThreadCount::parse(text, origin() + ": " + key);
}

void Config::read(const std::string& key, std::vector<int>& value) const {
  if (!has(key)) return;
  const YAML::Node node = impl_->node[key];
  try {
    if (!node.IsSequence()) throw YAML::Exception(YAML::Mark(), "not a list");
    value = node.as<std::vector<int>>();
  } catch (const YAML::Exception&) {
    std::ostringstream found;
    found << node;
    throw std::invalid_argument(origin() + ": " + key + " is '" + found.str() +
                                "'; expected a list of integers");
  }
}

void Config::check_keys(const std::vector<std::string>& known) const {
  if (!impl_->node.IsMap()) return;
  std::string unknown;
  std::vector<std::string> seen;
  for (const auto& entry : impl_->node) {
    const std::string key = entry.first.as<std::string>();
    // YAML maps hold each key once, but yaml-cpp keeps the first of two
    // silently: the second, likely the intended one, would be ignored.
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      throw std::invalid_argument(origin() + ": " + key +
                                  " is set twice; expected it once");
    }
    seen.push_back(key);
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      unknown += (unknown.empty() ? "" : ", ") + key;
    }
  }
  if (!unknown.empty()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument(origin() + ": unknown setting(s) " + unknown +
                                "; known settings: " + list);
  }
}

}  // namespace hairl
