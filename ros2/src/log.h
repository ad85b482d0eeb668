#pragma once
// gvdx-ros2's log: one line per event on stderr, repeated reasons throttled (a bad publisher
// sending at 10 Hz must not flood the log).

#include <chrono>
#include <map>
#include <string>

namespace gvdx_ros2 {

class Log {
 public:
  explicit Log(std::string who) : who_(std::move(who)) {}
  void info(const std::string& message) const;
  /// Logs message unless the same message was logged less than throttle_s ago.
  void warnThrottled(const std::string& message, double throttle_s = 5.0);

 private:
  std::string who_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

/// Set by SIGINT and SIGTERM (installStopHandlers): the loops end and the process exits.
bool stopRequested();
void installStopHandlers();

/// Wall-clock seconds since the Unix epoch (ROS time when no simulator runs the clock).
double wallSeconds();

}  // namespace gvdx_ros2
