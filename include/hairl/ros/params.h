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
// expected when it is set to something else (an int is taken as a double).
template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& key, const T& fallback) {
  if (!pnh.hasParam(key)) return fallback;
  T value;
  if (pnh.getParam(key, value)) return value;
  XmlRpc::XmlRpcValue raw;
  pnh.getParam(key, raw);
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
