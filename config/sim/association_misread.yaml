# The room (room.yaml) where 5 % of the sightings carry another landmark's id, as a marker decoded
# wrongly in blur would (docs/fastslam.md, unknown data association):
#   ddslam run config/sim/association_misread.yaml --backend fastslam --set fastslam.association=ml
extends: room.yaml
simulation:
  landmark_sensor:
    misread_probability: 0.05              # a sighting's id replaced by another landmark's, uniformly
