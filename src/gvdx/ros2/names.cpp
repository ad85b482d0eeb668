#include "gvdx/ros2/names.h"

#include <cctype>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

// One token of a name: non-empty, [A-Za-z0-9_], not starting with a digit.
bool validToken(const std::string& token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token[0]))) return false;
  for (char c : token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

bool validTokens(const std::string& path) {
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = path.find('/', begin);
    if (!validToken(path.substr(begin, end - begin))) return false;
    if (end == std::string::npos) return true;
    begin = end + 1;
  }
}

}  // namespace

std::string ddsTopicName(const std::string& ros_topic) {
  const std::string path =
      !ros_topic.empty() && ros_topic[0] == '/' ? ros_topic.substr(1) : ros_topic;
  if (!validTokens(path)) {
    throw InputError("topic '" + ros_topic +
                     "': not a ROS 2 topic name (tokens of [A-Za-z0-9_] separated by '/', "
                     "none empty or starting with a digit)");
  }
  return "rt/" + path;
}

std::string ddsTypeName(const std::string& ros_type) {
  const std::size_t a = ros_type.find('/');
  const std::size_t b = a == std::string::npos ? a : ros_type.find('/', a + 1);
  if (b == std::string::npos || ros_type.substr(a + 1, b - a - 1) != "msg" ||
      !validToken(ros_type.substr(0, a)) || !validToken(ros_type.substr(b + 1))) {
    throw InputError("type '" + ros_type + "': not a ROS 2 message type (pkg/msg/Name)");
  }
  return ros_type.substr(0, a) + "::msg::dds_::" + ros_type.substr(b + 1) + "_";
}

}  // namespace gvdx
