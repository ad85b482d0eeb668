sim: {max_time_s: 100, stuck_time_s: 30.0}
