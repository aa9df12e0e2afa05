# The conventional truck (Table 1) against radial trucks: wheelset mass and yaw inertia
# +20 % for the steering arms, soft primary pads, bending stiffness fixed
# (design/catalog/radial.yaml), at two interaxle shear stiffnesses, one double the other.
name: interconnection, conventional against radial trucks, 2.5 degree curve at 50 ft/s
base: baseline
set:
  run.output_interval: "5 ms"
list:
  base: [baseline, radial, radial]
  vehicle.interaxle.shear_stiffness: ["0 lbf/ft", "600000 lbf/ft", "1200000 lbf/ft"]
keep: [ws1_aoa, ws1_flange_force_left, ws2_aoa]
plots:
  - {x: vehicle.interaxle.shear_stiffness, y: [ws1_peak_flange_force_N]}
  - {x: vehicle.interaxle.shear_stiffness, y: [ws1_peak_aoa_rad, ws2_peak_aoa_rad]}
  - {x: vehicle.interaxle.shear_stiffness, y: [total_wear_work_J]}
  - {history: ws1_aoa}
  - {history: ws1_flange_force_left}
threads: 2
