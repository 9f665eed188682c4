// Configuration read from YAML, with a clear message for every mistake.
//
// A config struct lists its fields once, in a visit() method:
//
//   template <class V> void visit(V& v) { v("lr", lr); v("epochs", epochs); }
//
// read_config() fills it from a Config section (keeping the struct's defaults
// for absent keys and refusing unknown keys and values of the wrong type);
// config_to_yaml() writes it back (checkpoints store their configuration so).
#pragma once

#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace hairl {

// A thread count that may be "auto": every core this process may use.
struct ThreadCount {
  int count = 0;  // 0 is auto
  bool is_auto() const { return count == 0; }
  // The count itself, or available_cores() for auto.
  int resolve() const;
  // "auto" or an integer 1 to 4096; throws std::invalid_argument naming
  // `what` (a config key, a command-line flag) otherwise.
  static ThreadCount parse(const std::string& text, const std::string& what);
};

class Config {
 public:
  Config();  // empty
  // Throws std::invalid_argument naming the file and the YAML error.
  static Config from_file(const std::string& path);
  static Config from_string(const std::string& text,
                            const std::string& origin = "configuration");

  bool has(const std::string& key) const;
  // A nested map; empty when absent. Throws when `key` is not a map.
  Config section(const std::string& key) const;
  // Where this section came from, for messages ("ppo.yaml: ppo").
  const std::string& origin() const;

  // Each reads `key` into `value` when present, leaving it as it is when
  // absent; throws std::invalid_argument naming the key, the value found
  // and the type expected.
  void read(const std::string& key, bool& value) const;
  void read(const std::string& key, int& value) const;
  void read(const std::string& key, uint64_t& value) const;
  void read(const std::string& key, double& value) const;
  void read(const std::string& key, std::string& value) const;
  void read(const std::string& key, std::vector<int>& value) const;
  // "auto" or a positive integer.
  void read(const std::string& key, ThreadCount& value) const;

  // Throws std::invalid_argument listing the keys of this section that
  // are not in `known`.
  void check_keys(const std::vector<std::string>& known) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

namespace detail {
struct KeyCollector {
  std::vector<std::string> keys;
  template <class T>
  void operator()(const char* key, T&) {
    keys.push_back(key);
  }
};
struct ConfigReader {
  const Config& config;
  template <class T>
  void operator()(const char* key, T& value) {
    config.read(key, value);
  }
};
struct YamlWriter {
  std::ostringstream out;
  void operator()(const char* key, const std::string& value) {
    out << key << ": \"";
    for (char c : value) out << (c == '"' || c == '\\' ? "\\" : "") << c;
    out << "\"\n";
  }
  void operator()(const char* key, const std::vector<int>& value) {
    out << key << ": [";
    for (size_t i = 0; i < value.size(); ++i)
      out << (i ? ", " : "") << value[i];
    out << "]\n";
  }
  void operator()(const char* key, ThreadCount value) {
    out << key << ": ";
    if (value.is_auto()) {
      out << "auto\n";
    } else {
      out << value.count << "\n";
    }
  }
  void operator()(const char* key, bool value) {
    out << key << ": " << (value ? "true" : "false") << "\n";
  }
  void operator()(const char* key, double value) {
    out.precision(17);
    out << key << ": " << value << "\n";
  }
  template <class T>
  void operator()(const char* key, const T& value) {
    out << key << ": " << value << "\n";
  }
};
}  // namespace detail

// Fills `config` from `section`; unknown keys are refused.
template <class T>
void read_config(const Config& section, T& config) {
  detail::KeyCollector keys;
  config.visit(keys);
  section.check_keys(keys.keys);
  detail::ConfigReader reader{section};
  config.visit(reader);
  config.validate();
}

// A copy is visited: visit() is written once, for reading and writing.
template <class T>
std::string config_to_yaml(T config) {
  detail::YamlWriter writer;
  config.visit(writer);
  return writer.out.str();
}

}  // namespace hairl
