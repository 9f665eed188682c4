// Node parameters that refuse a value of the wrong type. NodeHandle::param
// falls back to its default silently when the value has another type
// (iterations:=ten would train the default); this names the parameter and
// the value instead.
#pragma once

#include <ros/node_handle.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hairl {

// ~key as a T, or `fallback` when it is not set. Throws
// std::invalid_argument naming the parameter, its value and the type
// expected when it is set to something else (an int is taken as a double,
// and as its digits for a string).
template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& key, const T& fallback) {
  if (!pnh.hasParam(key)) return fallback;
  T value;
  if (pnh.getParam(key, value)) return value;
  XmlRpc::XmlRpcValue raw;
  pnh.getParam(key, raw);
  // roslaunch types a value that looks like a number (output:=123, a run
  // folder): a string parameter takes its digits.
  if constexpr (std::is_same_v<T, std::string>) {
    if (raw.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      return std::to_string(static_cast<int>(raw));
    }
  }
  std::ostringstream shown;
  raw.write(shown);
  const char* expected = std::is_same_v<T, bool>     ? "true or false"
                         : std::is_same_v<T, int>    ? "an integer"
                         : std::is_same_v<T, double> ? "a number"
                                                     : "a string";
  throw std::invalid_argument(pnh.resolveName(key) + " is '" + shown.str() +
                              "'; expected " + expected);
}

}  // namespace hairl
