name: bad optimisation
base: radial
scenarios:
  - name: spiral entry
    set: {run.duration: "1 s"}
  - name: sharp curve
    set: {run.duration: "1 s", track.degree_of_curve: "5 deg"}
    weight: -1
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 6, seed: 1}
