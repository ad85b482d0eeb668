#include "gvdx_ros/params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cstdio>
#include <string>
#include <vector>

namespace gvdx_ros {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// A parameter value as a YAML scalar.
std::string yamlScalar(XmlRpc::XmlRpcValue& v, const std::string& name) {
  char buf[64];
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return bool(v) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(int(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
      std::snprintf(buf, sizeof buf, "%.17g", double(v));
      return buf;
    case XmlRpc::XmlRpcValue::TypeString:
      return quoted(std::string(v));
    default:
      throw BridgeInputError("parameter " + name + ": expected a number, bool or string");
  }
}

std::string replaced(std::string s, char from, char to) {
  for (char& c : s) {
    if (c == from) c = to;
  }
  return s;
}

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

template <class T>
bool NodeParams::read(const std::string& name, T& value, const char* expected) {
  own_.insert(name);
  if (!nh_.hasParam(name)) return false;
  if (!nh_.getParam(name, value))
    throw BridgeInputError("parameter " + nh_.resolveName(name) + ": expected " + expected);
  return true;
}

std::string NodeParams::text(const std::string& name, const std::string& fallback) {
  std::string value = fallback;
  read(name, value, "a string");
  return value;
}

bool NodeParams::flag(const std::string& name, bool fallback) {
  bool value = fallback;
  read(name, value, "true or false");
  return value;
}

double NodeParams::number(const std::string& name, double fallback, double lo, double hi) {
  double value = fallback;
  if (read(name, value, "a number") && !(value >= lo && value <= hi)) {
    throw BridgeInputError("parameter " + nh_.resolveName(name) + ": " + shown(value) +
                           " is outside [" + shown(lo) + ", " + shown(hi) + "]");
  }
  return value;
}

int NodeParams::integer(const std::string& name, int fallback, int lo, int hi) {
  int value = fallback;
  if (read(name, value, "an integer") && !(value >= lo && value <= hi)) {
    throw BridgeInputError("parameter " + nh_.resolveName(name) + ": " + std::to_string(value) +
                           " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return value;
}

ConfigRequest NodeParams::config() {
  ConfigRequest request;
  request.file = text("config", "");
  request.sensor = text("sensor", "");
  if (nh_.hasParam("robots")) {  // the team size: configuration key sim.robots, named shorter
    if (nh_.hasParam("sim/robots")) {
      throw BridgeInputError("parameters " + nh_.resolveName("robots") + " and " +
                             nh_.resolveName("sim/robots") + " both set the team size: set one");
    }
    // After ~config: like every parameter, it overrides the file. The core checks it again.
    request.settings.push_back("sim.robots=" + std::to_string(integer("robots", 1, 1, 8)));
  }
  std::set<std::string> keys;
  for (const auto& k : configKeys()) keys.insert(replaced(k, '.', '/'));
  const std::string ns = nh_.getNamespace() + "/";
  std::vector<std::string> names;
  nh_.getParamNames(names);
  for (const auto& full : names) {
    if (full.rfind(ns, 0) != 0) continue;
    const std::string key = full.substr(ns.size());
    if (own_.count(key)) continue;
    if (!keys.count(key)) {
      throw BridgeInputError("parameter " + full +
                             ": neither a parameter of this node nor a configuration key (docs/" +
                             "ros.md lists the node's, `gvdx config` the keys)");
    }
    XmlRpc::XmlRpcValue value;
    nh_.getParam(key, value);
    request.settings.push_back(replaced(key, '/', '.') + "=" + yamlScalar(value, full));
  }
  return request;
}

std::string robotPrefix(int robots, int robot) {
  return robots == 1 ? "" : "robot_" + std::to_string(robot + 1) + "/";
}

}  // namespace gvdx_ros
