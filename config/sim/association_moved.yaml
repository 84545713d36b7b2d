# The room (room.yaml) where landmark 7 is carried 2.1 m away halfway through (at 75 s), while the
# robot is on its second lap: known association pulls the map and the robot towards the new place;
# association ml's existence counters drop the old landmark and map the new one (docs/fastslam.md):
#   ddslam run config/sim/association_moved.yaml --backend fastslam --set fastslam.association=ml
extends: room.yaml
simulation:
  landmark_moves:                          # id: [at_s, x_m, y_m]; the landmarks' truth is where they end
    "7": [75.0, 6.0, 2.3]
