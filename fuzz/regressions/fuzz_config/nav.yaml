nav:
  planner: dijkstra
