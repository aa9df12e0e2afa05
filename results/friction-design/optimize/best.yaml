# The optimised design of study 'radial truck with friction elements, wear work on three curves, critical speed above 35 m/s' on its first scenario.
name: The optimised design of study 'radial truck with friction elements, wear work on three curves, critical speed above 35 m/s' on its first scenario (radial truck with friction elements, 2.5 degree curve entry)
vehicle:
  wheelset:
    mass: 91.92 slug
    spin_inertia: 53.1 slug*ft^2
    yaw_inertia: 538.2 slug*ft^2
    half_contact_spacing: 2.46 ft
  truck:
    sideframe_mass: 24.0 slug
    sideframe_yaw_inertia: 77.6 slug*ft^2
    bolster_mass: 36.1 slug
    bolster_roll_inertia: 178.6 slug*ft^2
    bolster_yaw_inertia: 178.6 slug*ft^2
    half_wheelbase: 2.8 ft
    half_sideframe_spacing: 3.25 ft
    sideframe_cg_height: 0.824 ft
    bolster_cg_height: 0.824 ft
  carbody:
    mass: 1102.0 slug
    roll_inertia: 13000.0 slug*ft^2
    yaw_inertia: 234000.0 slug*ft^2
    cg_height: 2.994 ft
    hinge_height: 2.994 ft
    half_truck_spacing: 18.6 ft
    torsional_stiffness: 3e7 N*m/rad
  primary:
    longitudinal_stiffness: 1459390.2937206363 N/m
    longitudinal_damping: 0.0 lbf*s/ft
    lateral_stiffness: 5966140.4541615602 N/m
    lateral_damping: 0.0 lbf*s/ft
  interaxle:
    shear_stiffness: 9873012.0800328422 N/m
    bending_stiffness: 105984.39405725036 N*m
  secondary:
    type: coulomb
    lateral_stiffness: 61932.0 lbf/ft
    vertical_stiffness: 257150.0 lbf/ft
    warp_stiffness: 3729000.0 lbf*ft/rad
    centreplate_stiffness: 0.0 lbf*ft/rad
    lateral_breakout: 21122.55088907103 N
    vertical_breakout: 5783.1085269218675 N
    warp_breakout: 6824.6261623163691 N*m
    centreplate_breakout: 912.9403902504796 N*m
    lateral_band: 0.05 ft/s
    vertical_band: 0.02 ft/s
    warp_band: 0.01 rad/s
    centreplate_band: 0.01 rad/s
    lateral_presliding_stiffness: 6.53e7 N/m
    vertical_presliding_stiffness: 6.23e7 N/m
    warp_presliding_stiffness: 2.54e7 N*m/rad
    centreplate_presliding_stiffness: 3.90e5 N*m/rad
  side_bearing:
    preload: 4500 lbf
    friction_coefficient: 0.3
    half_spacing: 25 in
  wheel_rail:
    creep_lateral: 994670.0 lbf
    creep_lateral_spin: 4607.0 lbf*ft
    creep_spin: 77.7 lbf*ft^2
    creep_longitudinal: 1153000.0 lbf
    creep_convention: patch
    creep_reduction: 1.0
    friction_coefficient: 0.5
    rail_lateral_stiffness: 1500000.0 lbf/ft
    rail_lateral_damping: 16000.0 lbf*s/ft
model:
  track_twist: on
  load_transfer: dynamic
stability:
  speed_high: 90 m/s
  scan_points: 18
contact:
  type: new_freight_wheel
  model: elastic
  youngs_modulus: 210e9 Pa
  poisson_ratio: 0.28
  wheel_radius: 18 in
  taper: 0.05
  flange_angle: 75 deg
  flange_height: 1 in
  throat_radius: 0.75 in
  flange_clearance: 0.375 in
  track_gauge: 56.5 in
  gauge_depth: 0.625 in
  rail_head_width: 2.9375 in
  rail_crown_radius: 10 in
  rail_corner_radius: 0.5 in
  table_step: 0.05 mm
  table_half_range: 1 in
  flange_contact_angle: 15 deg
track:
  tangent_length: 10 ft
  spiral_length: 150 ft
  curve_length: 500 ft
  degree_of_curve: 2.5 deg
run:
  speed: 50 ft/s
  cant_deficiency: 0 deg
  duration: 6 s
  output_interval: 1 ms
  integrator: bdf
  relative_tolerance: 1e-6
  absolute_tolerance: 1e-9
  max_step: 10 ms
  bdf_relative_tolerance: 1e-6
  bdf_displacement_tolerance: 1e-8
  bdf_rate_tolerance: 1e-6
  bdf_max_step: 50 ms
  bdf_max_order: 2
  bdf_events: on
  rk4_step: 1 ms
  thesis_off_flange_step: 1 ms
  thesis_on_flange_step: 0.25 ms
