# The 5 degree curve at its balancing speed of 50 ft/s: peak net lateral flange force of
# the lead wheelset against the rail's lateral stiffness k_T, rigid rails included (k_T = 0
# means rigid in the case format). DECIDED: "net lateral flange force" is the lateral force
# the flanging wheel puts on its rail, the flange's normal force net of the creep force on
# the same wheel (the L of L/V, ws1_peak_wheel_lateral_force_N); the wheelset's net, both
# wheels together, is ws1_peak_net_lateral_force_N.
#
# The rail model (model/README.md): each rail under each wheelset is massless, a spring
# k_T and a damper b_T to ground, loaded by its wheel's lateral force. DECIDED: a massless
# first-order element has no critical damping of its own, so "critical" is that of the
# wheelset's lateral mass on the rail spring, b_crit = 2 sqrt(k_T m_W), m_W = 76.6 slug;
# b_T = 0.31 b_crit = 0.62 sqrt(76.6 k_T) in lbf s/ft for k_T in lbf/ft:
#   k_T (lbf/ft)  0.25e6  0.5e6  1e6   1.5e6  3e6   6e6    12e6
#   b_T (lbf s/ft) 2713    3837   5426  6646   9399  13292  18798
name: rail flexibility, 5 degree curve at 50 ft/s, rail damping 31 % of critical
base: baseline
set:
  track.degree_of_curve: "5 deg"
list:
  vehicle.wheel_rail.rail_lateral_stiffness: ["0 lbf/ft", "250000 lbf/ft", "500000 lbf/ft", "1000000 lbf/ft", "1500000 lbf/ft", "3000000 lbf/ft", "6000000 lbf/ft", "12000000 lbf/ft"]
  vehicle.wheel_rail.rail_lateral_damping: ["0 lbf*s/ft", "2713 lbf*s/ft", "3837 lbf*s/ft", "5426 lbf*s/ft", "6646 lbf*s/ft", "9399 lbf*s/ft", "13292 lbf*s/ft", "18798 lbf*s/ft"]
keep: [ws1_flange_force_left]
plots:
  - {x: vehicle.wheel_rail.rail_lateral_stiffness, y: [ws1_peak_wheel_lateral_force_N, ws1_peak_flange_force_N]}
  - {x: vehicle.wheel_rail.rail_lateral_stiffness, y: [ws1_peak_net_lateral_force_N]}
  - {history: ws1_flange_force_left}
threads: 2
