# map_merge: several robots' landmark maps into one (docs/multi_robot.md). The defaults serve
# (docs/configuration.md lists every key); what a graph sets is the robots:
#   ddslam run tests/data/mrclam/Dataset6 --robots 1-5 --backend fastslam   (sets them itself)
#   map_merge --config config/map_merge.yaml --set map_merge.robots=[robot1,robot2]
map_merge:
  robots: [robot1, robot2]
