target_sources(gvdx_frontier PRIVATE enclosed_unknown.cpp wavefront.cpp goal_blacklist.cpp standing.cpp information_gain.cpp
  view_pose.cpp)
