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
#include <type_traits>
#include <utility>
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

// A setting with a fixed set of values is an enum spelled by name in YAML.
// Beside the enum, declare (found by argument-dependent lookup)
//
//   const EnumNames<Kind>& enum_names(Kind);  // every value with its name
//
// and visit() takes the field like any other.
template <class E>
using EnumNames = std::vector<std::pair<E, const char*>>;

// The name of `value`.
template <class E>
const char* enum_name(E value) {
  for (const auto& [known, name] : enum_names(value)) {
    if (known == value) return name;
  }
  return "?";
}

// The names of E's values, quoted: "'a', 'b' or 'c'".
template <class E>
std::string enum_choices() {
  const EnumNames<E>& names = enum_names(E{});
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) {
    text += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
    text += "'" + std::string(names[i].second) + "'";
  }
  return text;
}

// The value named `text`; throws std::invalid_argument naming `what` (a
// config key, a command-line flag), the text and the names expected.
template <class E>
E parse_enum(const std::string& text, const std::string& what) {
  for (const auto& [value, name] : enum_names(E{})) {
    if (text == name) return value;
  }
  throw std::invalid_argument(what + " is '" + text + "'; expected " +
                              enum_choices<E>());
}

class Config {
 public:
  Config();  // empty
  // Throws std::invalid_argument naming the file and the YAML error. A file
  // may start from another, `base: OTHER.yaml` (relative to its own folder):
  // every setting of OTHER, sections merged key by key, under its own.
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
  // One of the enum's names (see EnumNames above).
  template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
  void read(const std::string& key, E& value) const {
    std::string name = enum_name(value);
    read(key, name);
    value = parse_enum<E>(name, origin() + ": " + key);
  }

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
    if constexpr (std::is_enum_v<T>) {
      (*this)(key, std::string(enum_name(value)));
    } else {
      out << key << ": " << value << "\n";
    }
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
