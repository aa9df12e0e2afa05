name: bad trade-off
base: radial
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "2 s"}
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "2 s", run.speed: "40 ft/s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
objectives: [critical_speed, wear_work]
pareto: {algorithm: nsga2, population: 8, generations: 2, seed: 1, reference: {critical_speed: "10 m/s", wear_work: 3}}
threads: 1
