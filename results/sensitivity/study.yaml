# Which of the radial truck's suspension parameters matter for its curving and its
# stability (issue 22's worked example): the design space and scenarios of
# results/radial-truck/study.yaml (interaxle shear and bending stiffness, primary
# longitudinal and lateral stiffness, each over its range on a log scale; the 2.5 and 5
# degree curves at balance), screened by Morris and measured by Sobol's indices
# (scripts/sensitivity_study.sh runs both; `--set sensitivity.method=sobol`).
name: radial truck sensitivity over its design space
base: radial
scenarios:
  - name: 2.5 degree curve at balance (50 ft/s)
  - name: 5 degree curve at balance (50 ft/s)
    set: {track.degree_of_curve: "5 deg"}
design:
  - {name: k_S, path: vehicle.interaxle.shear_stiffness, lower: "1e5 lbf/ft", upper: "1e7 lbf/ft", scale: log}
  - {name: k_B, path: vehicle.interaxle.bending_stiffness, lower: "1e4 lbf*ft/rad", upper: "1e7 lbf*ft/rad", scale: log}
  - {name: k_PX, path: vehicle.primary.longitudinal_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
  - {name: k_PY, path: vehicle.primary.lateral_stiffness, lower: "1e5 lbf/ft", upper: "4e7 lbf/ft", scale: log}
objective: {metric: wear_work}
critical_speed: {target: "35 m/s"}   # so that each design's critical speed is computed
# Morris: 20 trajectories of 5 designs on 4 levels. Sobol: N = 256 (a power of 2), 256 x 6
# designs, 500 bootstrap resamples.
sensitivity: {method: morris, trajectories: 20, levels: 4, samples: 256, bootstrap: 500, seed: 1}
threads: 2
