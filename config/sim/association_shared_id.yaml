# The room (room.yaml) with a thirteenth marker printed with landmark 7's id, 4.5 m from it: known
# association takes both for one landmark (docs/fastslam.md, unknown data association):
#   ddslam run config/sim/association_shared_id.yaml --backend fastslam --set fastslam.association=ml
extends: room.yaml
simulation:
  landmarks:
    "18": [9.0, 2.4]
  landmark_sensor:
    id_aliases:                            # landmark: the id its marker carries
      "18": 7
