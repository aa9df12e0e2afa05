# 1 to 10 degree curves, each at its balancing speed, the 150 ft spiral. DECIDED: the
# superelevation is held at the baseline's (50 ft/s on 2.5 degrees: 0.0339 rad, about
# 1.9 in of cant) and the speed follows, V = sqrt(g R phi): the way a railway signs
# speeds on an existing line. Speeds from R = 50 ft / sin(D/2):
#   D (deg)   1     2     3     4     5     6     7     8     9     10
#   V (ft/s) 79.0  55.9  45.6  39.5  35.4  32.3  29.9  27.9  26.3  25.0
name: degree of curve at balance, 150 ft spiral
base: baseline
set:
  run.duration: "12 s"              # the 10 degree curve's 25 ft/s needs 8 s to the curve body
  track.curve_length: "1500 ft"     # the 1 degree curve's 79 ft/s runs 950 ft in 12 s
list:
  track.degree_of_curve: ["1 deg", "2 deg", "3 deg", "4 deg", "5 deg", "6 deg", "7 deg", "8 deg", "9 deg", "10 deg"]
  run.speed: ["79.0 ft/s", "55.9 ft/s", "45.6 ft/s", "39.5 ft/s", "35.4 ft/s", "32.3 ft/s", "29.9 ft/s", "27.9 ft/s", "26.3 ft/s", "25.0 ft/s"]
plots:
  - {x: track.degree_of_curve, y: [ws1_peak_lateral_m]}
  - {x: track.degree_of_curve, y: [ws1_peak_flange_force_N, ws3_peak_flange_force_N]}
  - {x: track.degree_of_curve, y: [ws1_peak_aoa_rad]}
threads: 2
