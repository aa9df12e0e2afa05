# Peak flange force of the lead wheelset against the entry spiral's length, 0 (a step
# into the curve) to 300 ft, into the same 2.5 degree curve at 50 ft/s.
name: spiral length, 2.5 degree curve at 50 ft/s
base: baseline
set:
  run.duration: "10 s"              # 300 ft of spiral and the trailing truck need 7.5 s
  track.curve_length: "1000 ft"
grid:
  track.spiral_length: {from: 0, to: 300, count: 7, unit: ft}
keep: [ws1_flange_force_left, ws1_aoa]
plots:
  - {x: track.spiral_length, y: [ws1_peak_flange_force_N, ws3_peak_flange_force_N]}
  - {x: track.spiral_length, y: [ws1_peak_aoa_rad]}
  - {history: ws1_flange_force_left}
threads: 2
