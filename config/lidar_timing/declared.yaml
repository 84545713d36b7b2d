# Beam timing as the scan message declares it (the ROS LaserScan convention: the stamp is the first
# beam's time, the beams run in measuring order, time_increment is true): an empty layer, so
# config/lidar_ingest.yaml's beam_timing defaults stand and nothing is rewritten.
