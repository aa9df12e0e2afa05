name: bad optimisation
base: radial
scenarios:
  - name: spiral entry
    set: {run.duration: "1 s"}
design:
  - {name: m_C, path: vehicle.carbody.mass, lower: "1e4 kg", upper: "1e9 kg"}
objective: {metric: wear_work, aggregate: weighted_sum}
solver: {algorithm: bobyqa, max_evaluations: 6, seed: 1}
