# SONIA's AUV7 in a pool, open-loop thrust steps (tests/data/recordings/x15_*.bag, y10_*.bag):
#   navtune import tests/data/recordings/y10_2017-11-18-22-52-01.bag \
#     --mapping configs/recordings/sonia-auv7.yaml --out out/sonia-y10
# The DVL is a Nortek DVL1000 read by SONIA's provider_dvl (2017): the twist and the pressure
# are fields of its bottom-track record, stamped in frame /ENU.
scenario: SONIA AUV7 pool run
sensors:
  - topic: /provider_imu/imu
    name: imu
    type: sensor_msgs/Imu
  - topic: /provider_dvl/dvl_twist
    name: dvl
    type: geometry_msgs/TwistStamped
    # TwistStamped has no covariance. Linear: (1 cm/s)^2, the scatter of consecutive readings in
    # both bags (0.6 to 1.2 cm/s). Angular: provider_dvl writes the DVL's time of velocity estimate
    # (s) there, not a rate (angular.x = angular.y ~ 0.0025, angular.z = 0); the huge variance
    # says "no information", and a filter must not fuse those three entries.
    variances: [1e-4, 1e-4, 1e-4, 1e6, 1e6, 1e6]
  - topic: /provider_dvl/dvl_pressure
    name: depth
    type: sensor_msgs/FluidPressure
    # The readings are in bar, not the message's pascals (the DVL1000 reports bar; provider_dvl
    # copies the number): 0.068 bar with the vehicle afloat in x15, up to 0.23 bar diving in y10.
    pressure_unit: bar
    # Gauge pressure: an absolute reading would be about 1.013 bar at the surface, and these are
    # 0.07 bar at 0.7 m, so the sensor reads 0 at the surface (zeroed in air). z is the depth of
    # the DVL's pressure port, 0.70 m with the vehicle afloat.
    surface_pressure: 0
    water_density: 997  # kg/m^3: fresh water of a pool at about 25 C
    # The message's variance is 0 ("unknown"): (1 cm)^2, above the 0.3 cm scatter at rest in x15.
    variances: [1e-4]
