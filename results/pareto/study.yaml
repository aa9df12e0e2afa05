# Stability against curving for the radial (steered) three-piece truck: the front of the
# linear critical speed (tangent track, new wheels) against the wear work of the
# thesis's curve entry (150 ft spiral into a 2.5 degree curve at its balancing speed of
# 50 ft/s), over the interaxle shear and bending stiffnesses and the primary (adapter
# pad) stiffnesses, with the conventional truck of Table 1 marked. Regenerate with
# scripts/pareto_study.sh.
name: radial truck, critical speed against wear work
base: radial
scenarios:
  - name: 2.5 degree curve at balance (50 ft/s)
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_B, path: vehicle.interaxle.bending_stiffness, lower: "1e4 lbf*ft/rad", upper: "1e7 lbf*ft/rad", scale: log}
  - {name: k_PX, path: vehicle.primary.longitudinal_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
  - {name: k_PY, path: vehicle.primary.lateral_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
objectives: [critical_speed, wear_work]
marked:
  - {name: conventional truck, base: baseline}
pareto:
  algorithm: nsga2
  population: 40
  generations: 40
  seed: 1
  reference: {critical_speed: "20 m/s", wear_work: 3.0}
threads: 2
