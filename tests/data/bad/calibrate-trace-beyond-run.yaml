name: bad calibration
base: coulomb
parameters:
  - {name: F_Y0, path: vehicle.secondary.lateral_breakout, lower: "917 lbf", upper: "14676 lbf"}
scenarios:
  - name: curve entry
    set: {run.duration: "1 s"}
    trace: ../traces/two-seconds.csv
fit: {loss: huber, loss_scale: 3, max_iterations: 2}
threads: 1
