# Ten robots in config/sim/room.yaml's room (simulation.robots, datasets/simulator.hpp), for the
# cost of many robots at once: robots 1-5 drive the room's route, each from another of its corners,
# robots 6-10 config/sim/team.yaml's second route the same way; one seed each. They do not see
# each other. docs/multi_robot.md measures them at real time:
#   ddslam run config/sim/team10.yaml --robots 1-10 --backend fastslam --set replay.rate=1
#   ddslam run config/sim/team10.yaml --robots 1-5 --set replay.rate=1          (tinySLAM)
extends: room.yaml
simulation:
  robots:
    - seed: 1
      start: [8.5, 1.5, 1.5708]
      waypoints: [8.5, 6.5, 5.5, 6.5, 5.5, 3.5, 1.5, 3.5, 1.5, 6.5, 3.0, 6.5, 3.0, 1.5, 8.5, 1.5]
    - seed: 2
      start: [5.5, 6.5, -1.5708]
      waypoints: [5.5, 3.5, 1.5, 3.5, 1.5, 6.5, 3.0, 6.5, 3.0, 1.5, 8.5, 1.5, 8.5, 6.5, 5.5, 6.5]
    - seed: 3
      start: [5.5, 3.5, 3.1416]
      waypoints: [1.5, 3.5, 1.5, 6.5, 3.0, 6.5, 3.0, 1.5, 8.5, 1.5, 8.5, 6.5, 5.5, 6.5, 5.5, 3.5]
    - seed: 4
      start: [1.5, 3.5, 1.5708]
      waypoints: [1.5, 6.5, 3.0, 6.5, 3.0, 1.5, 8.5, 1.5, 8.5, 6.5, 5.5, 6.5, 5.5, 3.5, 1.5, 3.5]
    - seed: 5
      start: [3.0, 6.5, -1.5708]
      waypoints: [3.0, 1.5, 8.5, 1.5, 8.5, 6.5, 5.5, 6.5, 5.5, 3.5, 1.5, 3.5, 1.5, 6.5, 3.0, 6.5]
    - seed: 6
      start: [5.5, 6.2, -1.5708]
      waypoints: [5.5, 1.5, 8.5, 1.5, 8.5, 3.8, 5.2, 3.8, 5.2, 6.2, 5.5, 6.2]
    - seed: 7
      start: [5.5, 1.5, 0.0000]
      waypoints: [8.5, 1.5, 8.5, 3.8, 5.2, 3.8, 5.2, 6.2, 5.5, 6.2, 5.5, 1.5]
    - seed: 8
      start: [8.5, 1.5, 1.5708]
      waypoints: [8.5, 3.8, 5.2, 3.8, 5.2, 6.2, 5.5, 6.2, 5.5, 1.5, 8.5, 1.5]
    - seed: 9
      start: [8.5, 3.8, 3.1416]
      waypoints: [5.2, 3.8, 5.2, 6.2, 5.5, 6.2, 5.5, 1.5, 8.5, 1.5, 8.5, 3.8]
    - seed: 10
      start: [5.2, 3.8, 1.5708]
      waypoints: [5.2, 6.2, 5.5, 6.2, 5.5, 1.5, 8.5, 1.5, 8.5, 3.8, 5.2, 3.8]
