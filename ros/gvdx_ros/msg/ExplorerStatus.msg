# Published on the explorer's ~status (latched), on every state change and at ~status_rate.
Header header

# state is one of the constants below
string state
string WAITING_FOR_MAP = waiting_for_map
string WAITING_FOR_TF = waiting_for_tf
string WAITING_FOR_MOVE_BASE = waiting_for_move_base
string IDLE = idle
string EXPLORING = exploring
string STOPPED = stopped
string RETURNING = returning
string FINISHED = finished
string FAILED = failed

string method            # gvd, nearest, greedy, rrt, mexplore
string message           # human readable detail of the last event

bool has_goal
geometry_msgs/Pose goal  # in the map frame, valid when has_goal

uint32 goals_sent
uint32 goals_succeeded
uint32 goals_aborted     # ABORTED / REJECTED by move_base
uint32 goals_preempted   # cancelled by the explorer (replanned or stopped)
uint32 goals_no_progress # cancelled because the robot made no progress

float64 known_fraction   # known cells / all cells of the current map (the explorer's belief)
float64 elapsed          # seconds (ROS time) since exploration started
