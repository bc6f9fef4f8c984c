# robot_localization's test2.bag (tests/data/recordings): a Jackal in Gazebo.
#   navtune import tests/data/recordings/test2.bag --mapping configs/recordings/test2.yaml --out out/test2
# The ROS 2 conversions of its first 10 s (ros2_test2, ros2_test2_*.mcap) import with it too.
scenario: robot_localization test2.bag (Jackal in Gazebo)
sensors:
  - topic: /imu/data
    name: imu
    type: sensor_msgs/Imu
  - topic: /jackal_velocity_controller/odom
    name: odom
    type: nav_msgs/Odometry
