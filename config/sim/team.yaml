# Two robots in config/sim/room.yaml's room (simulation.robots: one entry per robot, each with its
# own seed and any key of the robot section; datasets/simulator.hpp). They drive the same walls and
# landmarks and do not see each other. Map them at once, one graph per robot, merged by map_merge:
#   ddslam run config/sim/team.yaml --robots 1-2               (tinySLAM: the grids matched)
#   ddslam run config/sim/team.yaml --robots 1-2 --backend fastslam   (the landmarks shared)
#   ddslam run config/sim/team.yaml --robot 2                  (robot 2 alone)
extends: room.yaml
simulation:
  robots:
    - seed: 1                              # robot 1: the room's own robot and route
    - seed: 2                              # robot 2: from the far corner, around the right half
      start: [8.5, 6.2, 3.1416]
      waypoints: [5.5, 6.2, 5.5, 1.5, 8.5, 1.5, 8.5, 3.8, 5.2, 3.8, 5.2, 6.2]
