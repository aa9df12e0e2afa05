# Thesis Figs. 3.1-3.4: the baseline car (Table 1, viscous secondary, new 1:20 wheels)
# through the 150 ft spiral into the 2.5 degree curve at its balancing speed of 50 ft/s.
# One point; the time histories of the four wheelsets are the result.
name: baseline curve entry (thesis Figs. 3.1-3.4)
base: baseline
set:
  run.output_interval: "5 ms"
list:
  run.speed: ["50 ft/s"]
keep: [ws1_lateral, ws2_lateral, ws3_lateral, ws4_lateral,
       ws1_aoa, ws2_aoa, ws3_aoa, ws4_aoa,
       ws1_flange_force_left, ws2_flange_force_left, ws3_flange_force_left, ws4_flange_force_left,
       ws1_wear_number, ws2_wear_number, ws3_wear_number, ws4_wear_number]
plots:
  - {history: [ws1_lateral, ws2_lateral, ws3_lateral, ws4_lateral]}        # Fig. 3.1
  - {history: [ws1_aoa, ws2_aoa, ws3_aoa, ws4_aoa]}                        # Fig. 3.2
  # The curve is to the right: the left wheels are the outer ones.
  - {history: [ws1_flange_force_left, ws2_flange_force_left, ws3_flange_force_left, ws4_flange_force_left]}  # Fig. 3.3
  - {history: [ws1_wear_number, ws2_wear_number, ws3_wear_number, ws4_wear_number]}  # Fig. 3.4
