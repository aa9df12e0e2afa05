name: bad optimisation
base: radial
scenarios:
  - name: spiral entry
    set: {run.duration: "1 s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_S2, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft"}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 6, seed: 1}
