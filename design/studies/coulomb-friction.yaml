# The Coulomb friction secondary of Table 2 (design/catalog/coulomb.yaml) against the
# viscous baseline, same curve entry.
name: Coulomb friction secondary against viscous, 2.5 degree curve at 50 ft/s
base: baseline
set:
  run.output_interval: "5 ms"
list:
  base: [baseline, coulomb]
keep: [ws1_lateral, ws1_aoa, ws1_flange_force_left, truck1_warp, carbody_roll]
plots:
  - {x: base, y: [ws1_peak_flange_force_N, ws3_peak_flange_force_N]}
  - {x: base, y: [total_wear_work_J]}
  - {history: ws1_aoa}
  - {history: truck1_warp}
  - {history: carbody_roll}
threads: 2
