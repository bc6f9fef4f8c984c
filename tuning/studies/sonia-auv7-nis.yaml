# The study sonia-auv7-likelihood subject to consistency: the same innovation likelihood on the y10
# pool run, while each input's NIS per dof over the training recording stays in its 95 %
# chi-square band (docs/tuning.md, "Consistency as a constraint"); checked on the x15 run. A
# likelihood tuning can fit one input's innovations at the expense of another's; the constraint
# asks Q to describe every input. Only Q is free (R is each message's covariance).
name: sonia-auv7-nis
filter: ../../configs/filters/sonia-auv7-ekf.yaml
recordings:
  mapping: ../../configs/recordings/sonia-auv7.yaml
  train: [../../tests/data/recordings/y10_2017-11-18-22-52-01.bag]
  validate: [../../tests/data/recordings/x15_2017-11-18-22-17-01.bag]
free:
  process_noise: {entries: all, bounds: [1e-6, 10]}
objective: {kind: innovation_nll, subject_to: {nis: all}}
optimizer: {name: ipopt, max_iterations: 500, max_evaluations: 3000, stagnation: off}
