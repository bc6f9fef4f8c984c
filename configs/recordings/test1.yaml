# robot_localization's test1.bag (tests/data/recordings): a Clearpath Husky driven outdoors.
#   navtune import tests/data/recordings/test1.bag --mapping configs/recordings/test1.yaml --out out/test1
scenario: robot_localization test1.bag (Husky outdoors)
sensors:
  - topic: /imu/data
    name: imu
    type: sensor_msgs/Imu
  - topic: /husky_velocity_controller/odom
    name: odom
    type: nav_msgs/Odometry
  - topic: /fix
    name: gps
    type: sensor_msgs/NavSatFix
    # The bag has no datum of its own: the first fix is the origin of the local ENU frame, as
    # navsat_transform_node takes it when wait_for_datum is false.
    datum: first_fix
