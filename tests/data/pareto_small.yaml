# A small trade-off for the tests: two design variables, a 2 s curve entry on RK4, eight
# designs for two generations, the conventional truck marked.
name: small trade-off
base: radial
scenarios:
  - name: spiral entry
    set: {run.integrator: rk4, run.duration: "2 s"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_PX, path: vehicle.primary.longitudinal_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
objectives: [critical_speed, wear_work]
marked:
  - {name: conventional truck, base: baseline}
pareto: {algorithm: nsga2, population: 8, generations: 2, seed: 3, reference: {critical_speed: "10 m/s", wear_work: 3}}
threads: 1
