#include "gvdx_ros/params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cstdio>
#include <set>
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

std::string slashed(std::string key) {
  for (char& c : key) {
    if (c == '.') c = '/';
  }
  return key;
}

}  // namespace

ConfigRequest configFromParams(const ros::NodeHandle& nh) {
  ConfigRequest request;
  nh.getParam("config", request.file);
  nh.getParam("sensor", request.sensor);
  std::set<std::string> keys, sections;
  for (const auto& k : configKeys()) {
    keys.insert(slashed(k));
    sections.insert(k.substr(0, k.find('.')));
  }
  const std::string ns = nh.getNamespace() + "/";
  std::vector<std::string> names;
  ros::NodeHandle(nh).getParamNames(names);
  for (const auto& full : names) {
    if (full.rfind(ns, 0) != 0) continue;
    const std::string key = full.substr(ns.size());
    if (!sections.count(key.substr(0, key.find('/')))) continue;  // the node's own parameter
    if (!keys.count(key)) {
      throw BridgeInputError("parameter " + full + ": no such configuration key (`gvdx config` " +
                             "lists them)");
    }
    XmlRpc::XmlRpcValue value;
    nh.getParam(key, value);
    std::string dotted = key;
    for (char& c : dotted) {
      if (c == '/') c = '.';
    }
    request.settings.push_back(dotted + "=" + yamlScalar(value, full));
  }
  return request;
}

}  // namespace gvdx_ros
