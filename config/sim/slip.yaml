# The room with wheels that slip and an IMU that does not: the base reports every turn 10 % larger than
# it makes (a skidding base) and a wheel spins now and then on a wet patch (4 events a minute, each
# 0.5 s of a 0.6 rad/s turn that never happened); the gyro sees the true turn, with its own bias and
# noise. The robot stands 3 s at the start and 1 s at every waypoint (where the gyro's bias is learned).
# Every other key is room.yaml's (`extends`). The wheel + gyro figure (docs/simulator.md) runs it:
#   ddslam run config/sim/slip.yaml            (wheels + gyro: odometry.imu.use rate)
#   ddslam run config/sim/slip.yaml --no-imu   (the wheels alone)
extends: room.yaml
simulation:
  robot:
    still_at_start_s: 3.0
    pause_at_waypoint_s: 1.0
    turn_slip_relative: 0.1                # the wheels report turns this much larger
    slip_events_per_min: 4.0               # a wheel spinning: mean events per minute while driving
    slip_event_s: 0.5                      # each lasting this long
    slip_event_rate_radps: 0.6             # adding +-this to the wheels' turn rate
  imu:
    rate_hz: 100.0
    gyro_sigma_radps: 0.003
    gyro_bias_radps: 0.015
    gyro_bias_walk_radps_per_sqrt_s: 0.0001
    accel_sigma_mps2: 0.05
