name: a sweep of 10^12 points
base: baseline
set: {run.duration: "1 s"}
grid:
  track.spiral_length: {from: 50, to: 300, count: 1000, unit: ft}
  run.speed: {from: 20, to: 60, count: 1000, unit: ft/s}
  vehicle.interaxle.shear_stiffness: {from: 1e5, to: 1e7, count: 1000, unit: lbf/ft}
  vehicle.primary.lateral_stiffness: {from: 1e6, to: 4e7, count: 1000, unit: lbf/ft}
