rosbag2_bagfile_information:
  version: 5
  storage_identifier: sqlite3
  duration:
    nanoseconds: 9982000000
  starting_time:
    nanoseconds_since_epoch: 47580000000
  message_count: 1407
  topics_with_message_count:
    - topic_metadata:
        name: /imu/data
        type: sensor_msgs/msg/Imu
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 500
    - topic_metadata:
        name: /jackal_velocity_controller/odom
        type: nav_msgs/msg/Odometry
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 499
    - topic_metadata:
        name: /odom/twist
        type: geometry_msgs/msg/TwistWithCovarianceStamped
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 100
    - topic_metadata:
        name: /odom/pose
        type: geometry_msgs/msg/PoseWithCovarianceStamped
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 100
    - topic_metadata:
        name: /tf
        type: tf2_msgs/msg/TFMessage
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 100
    - topic_metadata:
        name: /fix
        type: sensor_msgs/msg/NavSatFix
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 25
    - topic_metadata:
        name: /provider_dvl/dvl_twist
        type: geometry_msgs/msg/TwistStamped
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 40
    - topic_metadata:
        name: /provider_dvl/dvl_pressure
        type: sensor_msgs/msg/FluidPressure
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 40
    - topic_metadata:
        name: /notes
        type: std_msgs/msg/String
        serialization_format: cdr
        offered_qos_profiles: ""
      message_count: 3
  compression_format: ""
  compression_mode: ""
  relative_file_paths:
    - ros2_test2_0.db3
  files:
    - path: ros2_test2_0.db3
      starting_time:
        nanoseconds_since_epoch: 47580000000
      duration:
        nanoseconds: 9982000000
      message_count: 1407
