name: bad optimisation
base: radial
scenarios:
  - name: spiral entry
    set: {run.duration: "1 s"}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 6, seed: 1}
