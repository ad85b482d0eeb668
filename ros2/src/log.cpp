#include "log.h"

#include <atomic>
#include <csignal>
#include <cstdio>

namespace gvdx_ros2 {
namespace {

std::atomic<bool> stop_flag{false};

extern "C" void onStopSignal(int) {
  stop_flag = true;
}

}  // namespace

void Log::info(const std::string& message) const {
  std::fprintf(stderr, "%s: %s\n", who_.c_str(), message.c_str());
}

void Log::warnThrottled(const std::string& message, double throttle_s) {
  const auto now = std::chrono::steady_clock::now();
  const auto it = last_.find(message);
  if (it != last_.end() && now - it->second < std::chrono::duration<double>(throttle_s)) return;
  last_[message] = now;
  info(message);
}

bool stopRequested() {
  return stop_flag;
}

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace gvdx_ros2
