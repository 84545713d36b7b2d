# The room (room.yaml) where every landmark looks alike: every sighting carries id 0, as posts or
# reflectors with no code would. Known association maps all twelve onto one landmark; association ml
# tells them apart by where they are (docs/fastslam.md, unknown data association):
#   ddslam run config/sim/association_one_id.yaml --backend fastslam --set fastslam.association=ml
extends: room.yaml
simulation:
  landmark_sensor:
    reported_id: 0                         # every sighting's id (-1: each landmark its own)
