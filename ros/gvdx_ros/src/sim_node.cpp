// gvdx sim node: the gvdx simulator as a ROS world for machines without Gazebo. It owns simulated
// time (publishes /clock, runs real_time_factor times faster than the wall clock), the robot (tf
// map -> odom -> base_link -> laser, /odom), the laser (/scan), the mapper standing in for SLAM
// (map latched, map_updates) and the move_base action served by the gvdx navigation. A team
// (~robots > 1) shares the one map; each robot has its scan, odom, frames and move_base under
// robot_<i>/ (docs/ros.md).
//
// Every message is stamped with the simulated time the node keeps itself; pacing uses wall
// timers, so the node never waits on the /clock it publishes.

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/TransformStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gvdx_ros/SimStatus.h"
#include "gvdx_ros/conversions.h"
#include "gvdx_ros/params.h"

namespace gvdx_ros {
namespace {

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

// One robot's ROS side: its frames, topics and move_base server.
struct RobotIo {
  std::string odom_frame, base_frame, laser_frame;
  std::unique_ptr<MoveBaseServer> move_base;
  ros::Publisher scan_pub, odom_pub, path_pub;
};

class SimNode {
 public:
  // params: the node's private parameters; the node reads its own, the core the rest.
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh, NodeParams params)
      : nh_(nh),
        pnh_(pnh),
        map_frame_(params.text("map_frame", "map")),
        odom_frame_(params.text("odom_frame", "odom")),
        base_frame_(params.text("base_frame", "base_link")),
        laser_frame_(params.text("laser_frame", "laser")),
        real_time_factor_(params.number("real_time_factor", 10.0, -1.0, 1e6)),
        map_period_(1.0 / params.number("map_rate", 2.0, 0.01, 1000.0)),
        full_map_period_(params.number("full_map_period", 5.0, 0.0, 1e9)),
        min_map_subscribers_(params.integer("wait_for_map_subscribers", 0, 0, 1000)),
        core_(SimCore::create(options(readFaults(params)))) {
    dt_ = core_->dt();
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
    map_update_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("map_updates", 10);
    status_pub_ = pnh_.advertise<SimStatus>("status", 1, /*latch=*/true);
    std::vector<geometry_msgs::TransformStamped> lasers;
    for (int i = 0; i < core_->robots(); ++i) lasers.push_back(addRobot(i));
    static_tf_.sendTransform(lasers);

    // real_time_factor <= 0: as fast as the CPU allows.
    const double wall_period = real_time_factor_ > 0.0 ? dt_ / real_time_factor_ : 1e-4;
    timer_ = nh_.createWallTimer(ros::WallDuration(wall_period),
                                 [this](const ros::WallTimerEvent&) { step(); });
    ROS_INFO("gvdx sim: dt %.3f s, real_time_factor %.1f, %d robot(s), frames %s -> %s -> %s -> %s",
             dt_, real_time_factor_, core_->robots(), map_frame_.c_str(),
             robots_[0].odom_frame.c_str(), robots_[0].base_frame.c_str(),
             robots_[0].laser_frame.c_str());
  }

 private:
  // Robot i's frames, topics and move_base server (a team's under robot_<i + 1>/); returns its
  // base -> laser transform.
  geometry_msgs::TransformStamped addRobot(int i) {
    const std::string prefix = robotPrefix(core_->robots(), i);
    RobotIo r;
    r.odom_frame = prefix + odom_frame_;
    r.base_frame = prefix + base_frame_;
    r.laser_frame = prefix + laser_frame_;
    r.scan_pub = nh_.advertise<sensor_msgs::LaserScan>(prefix + "scan", 5);
    r.odom_pub = nh_.advertise<nav_msgs::Odometry>(prefix + "odom", 20);
    r.path_pub = pnh_.advertise<nav_msgs::Path>(prefix + "plan", 1);
    r.move_base = std::make_unique<MoveBaseServer>(nh_, prefix + "move_base", false);
    r.move_base->registerGoalCallback([this, i] { onGoal(i); });
    r.move_base->registerPreemptCallback([this, i] { onPreempt(i); });
    r.move_base->start();
    geometry_msgs::TransformStamped laser;
    laser.header.frame_id = r.base_frame;
    laser.child_frame_id = r.laser_frame;
    laser.transform = toTransformMsg({});  // the simulated laser sits at the robot centre
    robots_.push_back(std::move(r));
    return laser;
  }

  SimCore::Options options(NodeParams& params) const {
    SimCore::Options o;
    o.env = params.text("env", "");
    o.map_yaml = params.text("map", "");
    o.has_start =
        pnh_.hasParam("start_x") || pnh_.hasParam("start_y") || pnh_.hasParam("start_yaw");
    constexpr double kFar = 1e9;  // the core checks the start against the map
    o.start = {params.number("start_x", 0.0, -kFar, kFar),
               params.number("start_y", 0.0, -kFar, kFar),
               params.number("start_yaw", 0.0, -kFar, kFar)};
    o.seed = std::uint64_t(params.integer("seed", 1, 0, 2147483647));
    o.config = params.config();
    return o;
  }

  // Fault injection for tests and demos (all off by default): ~fault/abort_region [x0, y0, x1,
  // y1] aborts every move_base goal inside the box, as a move_base that cannot plan there;
  // ~fault/map_delay holds back map and map_updates for that many simulated seconds;
  // ~fault/tf_gap [t0, t1] stops map -> odom in that window (lost localisation);
  // ~fault/resize_at and ~fault/resize_pad grow the published map by pad cells on every side at
  // that time, moving its origin, as a SLAM map that grows.
  NodeParams& readFaults(NodeParams& params) {
    std::vector<double> v;
    params.own("fault/abort_region");
    params.own("fault/tf_gap");
    if (pnh_.getParam("fault/abort_region", v)) {
      if (v.size() != 4) throw BridgeInputError("~fault/abort_region: expected [x0, y0, x1, y1]");
      abort_region_ = v;
    }
    if (pnh_.getParam("fault/tf_gap", v)) {
      if (v.size() != 2) throw BridgeInputError("~fault/tf_gap: expected [t0, t1]");
      tf_gap_ = v;
    }
    map_delay_ = params.number("fault/map_delay", 0.0, 0.0, 1e9);
    const auto values = params.text("map_values", "trinary");
    if (values != "trinary" && values != "probability")
      throw BridgeInputError("~map_values: '" + values + "' is neither trinary nor probability");
    probability_map_ = values == "probability";
    resize_at_ = params.number("fault/resize_at", -1.0, -1.0, 1e9);
    resize_pad_ = params.integer("fault/resize_pad", 0, 0, 100000);
    return params;
  }

  bool inAbortRegion(const Pose& p) const {
    return abort_region_.size() == 4 && p.x >= abort_region_[0] && p.y >= abort_region_[1] &&
           p.x <= abort_region_[2] && p.y <= abort_region_[3];
  }

  // The published map: the mapper's map, padded by pad_ cells after ~fault/resize_at.
  int pad() const { return resize_at_ >= 0.0 && core_->time() >= resize_at_ ? resize_pad_ : 0; }

  void copyPublishedMap(int pad) {
    core_->copyMap(map_, probability_map_);
    if (pad == 0) return;
    Grid g;
    g.width = map_.width + 2 * pad;
    g.height = map_.height + 2 * pad;
    g.resolution = map_.resolution;
    g.origin_x = map_.origin_x - pad * map_.resolution;
    g.origin_y = map_.origin_y - pad * map_.resolution;
    g.data.assign(std::size_t(g.width) * std::size_t(g.height), -1);
    for (int y = 0; y < map_.height; ++y) {
      std::copy_n(map_.data.begin() + std::ptrdiff_t(y) * map_.width, map_.width,
                  g.data.begin() + std::ptrdiff_t(y + pad) * g.width + pad);
    }
    map_ = std::move(g);
  }

  // Simulated time starts at kTimeOffset so that no stamp is ever ros::Time(0) ("latest" in tf).
  ros::Time now() const { return ros::Time(kTimeOffset + core_->time()); }

  void onGoal(int i) {
    MoveBaseServer& move_base = *robots_[std::size_t(i)].move_base;
    const auto goal = move_base.acceptNewGoal();
    if (!goal) return;
    const auto& target = goal->target_pose;
    const std::string& frame = target.header.frame_id;
    if (!frame.empty() && frame != map_frame_ && frame != "/" + map_frame_) {
      core_->cancelGoal(i);
      move_base.setAborted(move_base_msgs::MoveBaseResult(),
                           "goal frame '" + frame + "' is not the map frame '" + map_frame_ + "'");
      return;
    }
    if (inAbortRegion(toPose(target.pose))) {
      core_->cancelGoal(i);
      move_base.setAborted(move_base_msgs::MoveBaseResult(),
                           "no plan: the goal is in ~fault/abort_region");
      return;
    }
    const double qnorm = std::abs(target.pose.orientation.x) + std::abs(target.pose.orientation.y) +
                         std::abs(target.pose.orientation.z) + std::abs(target.pose.orientation.w);
    core_->setGoal(toPose(target.pose), /*use_yaw=*/qnorm > 0.0, i);
    publishPlan(i);
  }

  void onPreempt(int i) {
    core_->cancelGoal(i);
    robots_[std::size_t(i)].move_base->setPreempted();
  }

  void step() {
    // Time stands still until the explorer (or whoever maps from us) listens.
    if (!started_ && int(map_pub_.getNumSubscribers()) < min_map_subscribers_) {
      rosgraph_msgs::Clock clock;  // a valid (non-zero) time for nodes that wait for one
      clock.clock = now();
      clock_pub_.publish(clock);
      ROS_INFO_THROTTLE(5.0, "gvdx sim: waiting for %d subscribers of %s (have %u)",
                        min_map_subscribers_, map_pub_.getTopic().c_str(),
                        map_pub_.getNumSubscribers());
      return;
    }
    if (!started_) {
      started_ = true;
      wall_start_ = ros::WallTime::now();
    }
    // Every robot moves one dt (in order, as gvdx::Simulation steps a team), then all report.
    std::vector<SimCore::Step> steps;
    for (int i = 0; i < core_->robots(); ++i) steps.push_back(core_->step(i));
    for (int i = 0; i < core_->robots(); ++i) reportGoal(i, steps[std::size_t(i)]);

    rosgraph_msgs::Clock clock;
    clock.clock = now();
    clock_pub_.publish(clock);
    publishTf();
    for (int i = 0; i < core_->robots(); ++i) {
      publishOdom(i);
      if (steps[std::size_t(i)].scanned) publishScan(i);
    }
    if (due(last_map_, map_period_)) publishMap();
    if (due(last_status_, 1.0)) publishStatus();
  }

  // The step's end of robot i's goal, or the feedback on the way.
  void reportGoal(int i, const SimCore::Step& s) {
    MoveBaseServer& move_base = *robots_[std::size_t(i)].move_base;
    if (!move_base.isActive()) return;
    if (s.goal == SimCore::GoalState::kSucceeded) {
      move_base.setSucceeded(move_base_msgs::MoveBaseResult(), "goal reached");
    } else if (s.goal == SimCore::GoalState::kAborted) {
      move_base.setAborted(move_base_msgs::MoveBaseResult(), s.goal_message);
    } else {
      move_base_msgs::MoveBaseFeedback feedback;
      feedback.base_position.header.frame_id = map_frame_;
      feedback.base_position.header.stamp = now();
      feedback.base_position.pose = toPoseMsg(core_->pose(i));
      move_base.publishFeedback(feedback);
    }
  }

  bool due(double& last, double period) {
    if (core_->time() + 1e-9 < last + period) return false;
    last = core_->time();
    return true;
  }

  void publishPlan(int i) {
    nav_msgs::Path path;
    path.header.stamp = now();
    path.header.frame_id = map_frame_;
    for (const auto& p : core_->path(i)) {
      geometry_msgs::PoseStamped ps;
      ps.header = path.header;
      ps.pose = toPoseMsg(p);
      path.poses.push_back(ps);
    }
    robots_[std::size_t(i)].path_pub.publish(path);
  }

  // map -> odom (identity: perfect localisation) and odom -> base_link of every robot.
  void publishTf() {
    const double t = core_->time();
    const bool lost = tf_gap_.size() == 2 && t >= tf_gap_[0] && t < tf_gap_[1];
    std::vector<geometry_msgs::TransformStamped> transforms;
    for (int i = 0; i < core_->robots(); ++i) {
      const RobotIo& r = robots_[std::size_t(i)];
      geometry_msgs::TransformStamped map_odom, odom_base;
      map_odom.header.stamp = odom_base.header.stamp = now();
      map_odom.header.frame_id = map_frame_;
      map_odom.child_frame_id = r.odom_frame;
      map_odom.transform = toTransformMsg({});
      odom_base.header.frame_id = r.odom_frame;
      odom_base.child_frame_id = r.base_frame;
      odom_base.transform = toTransformMsg(core_->pose(i));
      if (!lost) transforms.push_back(map_odom);  // localisation lost: no map -> odom
      transforms.push_back(odom_base);
    }
    tf_.sendTransform(transforms);
  }

  void publishOdom(int i) {
    const RobotIo& r = robots_[std::size_t(i)];
    nav_msgs::Odometry odom;
    odom.header.stamp = now();
    odom.header.frame_id = r.odom_frame;
    odom.child_frame_id = r.base_frame;
    odom.pose.pose = toPoseMsg(core_->pose(i));
    odom.twist.twist.linear.x = core_->velocity(i);
    odom.twist.twist.angular.z = core_->turnRate(i);
    r.odom_pub.publish(odom);
  }

  void publishScan(int i) {
    const auto& s = core_->lastScan(i);
    sensor_msgs::LaserScan scan;
    scan.header.stamp = now();
    scan.header.frame_id = robots_[std::size_t(i)].laser_frame;
    scan.angle_min = float(s.angle_min);
    scan.angle_increment = float(s.angle_increment);
    scan.angle_max = float(s.angle_min + s.angle_increment * double(s.ranges.size() - 1));
    scan.scan_time = float(s.period);
    scan.range_min = float(s.range_min);
    scan.range_max = float(s.range_max);
    scan.ranges = s.ranges;
    robots_[std::size_t(i)].scan_pub.publish(scan);
  }

  void publishMap() {
    if (core_->time() < map_delay_) return;
    const int pad = this->pad();
    Box changed = core_->takeChanged();
    const bool full =
        !map_published_ || pad != published_pad_ || due(last_full_map_, full_map_period_);
    if (!full && changed.empty()) return;
    copyPublishedMap(pad);
    published_pad_ = pad;
    changed = {changed.x0 + pad, changed.y0 + pad, changed.x1 + pad, changed.y1 + pad};
    if (full) {
      map_pub_.publish(toMsg(map_, map_frame_, now()));
      map_published_ = true;
    } else {
      map_update_pub_.publish(toUpdateMsg(map_, changed, map_frame_, now()));
    }
  }

  void publishStatus() {
    const auto m = core_->metrics();
    SimStatus status;
    status.header.stamp = now();
    status.sim_time = core_->time();
    status.coverage = m.coverage;
    status.path_length = m.path_length;
    status.collisions = m.collisions;
    status.robot_collisions = m.robot_collisions;
    const double wall = (ros::WallTime::now() - wall_start_).toSec();
    status.real_time_factor = wall > 0.0 ? core_->time() / wall : 0.0;
    status_pub_.publish(status);
  }

  static constexpr double kTimeOffset = 1.0;

  ros::NodeHandle nh_, pnh_;
  std::string map_frame_, odom_frame_, base_frame_, laser_frame_;
  double real_time_factor_, map_period_, full_map_period_, dt_ = 0.05;
  int min_map_subscribers_;
  // Set by readFaults() while core_ is made: declared before it.
  std::vector<double> abort_region_, tf_gap_;
  double map_delay_ = 0.0, resize_at_ = -1.0;
  int resize_pad_ = 0, published_pad_ = 0;
  bool probability_map_ = false;
  std::unique_ptr<SimCore> core_;
  std::vector<RobotIo> robots_;
  ros::Publisher clock_pub_, map_pub_, map_update_pub_, status_pub_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::WallTimer timer_;
  ros::WallTime wall_start_;
  double last_map_ = -1e9, last_full_map_ = 0.0, last_status_ = -1e9;
  bool map_published_ = false, started_ = false;
  Grid map_;
};

}  // namespace
}  // namespace gvdx_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  // The handles outlive the node: when the last one goes, ROS shuts down, and with it the
  // logging that has to report why the node could not start.
  ros::NodeHandle nh, pnh("~");
  try {
    gvdx_ros::SimNode node(nh, pnh, gvdx_ros::NodeParams(pnh));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("gvdx sim: %s", e.what());
    return 2;
  }
  return 0;
}
