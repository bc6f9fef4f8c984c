# The MPI tests' catalog: one IMU and one depth sensor, with or without a DVL and with or without a
# drone's surface fix: four suites, one searched over two resurfacing periods, the dearest pruned.
currency: EUR
operations: {cost_per_hour: 100, planned_hours: 50, source: estimate}
imu:
  - id: mems
    grade: 1
    price: {amount: 10, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1}
dvl:
  - {id: none}
  - id: d1
    grade: 1
    price: {amount: 100, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1, noise_sigma: 0.01}
usbl:
  - {id: none}
depth:
  - id: p
    grade: 1
    price: {amount: 5, source: estimate, verified: true}
    accuracy: {source: estimate, verified: false}
    model: {noise_amplitude: 1, noise_sigma: 0.2}
surface_fix:
  - {id: none}
  - id: drone
    grade: 1
    method: drone_camera
    time_lost_per_fix: 0
    cost_per_hour: 1
    price: {amount: 20, source: estimate, verified: false}
    accuracy: {source: estimate, verified: false}
    model: {noise_sigma: 0.05}
