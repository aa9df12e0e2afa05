# The design of the front of study 'radial truck on FRA class 4 track (3 seeds), critical speed against mean wear work' with the highest critical speed, on its first scenario.
name: The design of the front of study 'radial truck on FRA class 4 track (3 seeds), critical speed against mean wear work' with the highest critical speed, on its first scenario (radial truck 2.5 degree curve entry, viscous secondary)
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
  primary:
    longitudinal_stiffness: 1459398.233998226 N/m
    longitudinal_damping: 0.0 lbf*s/ft
    lateral_stiffness: 503141236.97318029 N/m
    lateral_damping: 0.0 lbf*s/ft
  interaxle:
    shear_stiffness: 1459395.5983707504 N/m
    bending_stiffness: 13568.779427578778 N*m
  secondary:
    type: viscous
    lateral_stiffness: 24000.0 lbf/ft
    vertical_stiffness: 265800.0 lbf/ft
    warp_stiffness: 4011000.0 lbf*ft/rad
    centreplate_stiffness: 50.0 lbf*ft/rad
    lateral_damping: 12645.0 lbf*s/ft
    vertical_damping: 7587.0 lbf*s/ft
    warp_damping: 9318.0 lbf*ft*s/rad
    centreplate_damping: 2409.0 lbf*ft*s/rad
  wheel_rail:
    creep_lateral: 994670.0 lbf
    creep_lateral_spin: 4607.0 lbf*ft
    creep_spin: 77.7 lbf*ft^2
    creep_longitudinal: 1153000.0 lbf
    creep_convention: thesis
    creep_reduction: 1.0
    friction_coefficient: 0.5
    rail_lateral_stiffness: 1500000.0 lbf/ft
    rail_lateral_damping: 16000.0 lbf*s/ft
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
  irregularities: [{fra_class: 4, seed: 1, start: 5 m, length: 300 m, longest: 100 m, channels: [alignment, cross_level]}]
run:
  speed: 50 ft/s
  cant_deficiency: 0 deg
  duration: 12 s
  output_interval: 1 ms
  integrator: bdf
  relative_tolerance: 1e-6
  absolute_tolerance: 1e-9
  max_step: 10 ms
  bdf_relative_tolerance: 3e-5
  bdf_displacement_tolerance: 3e-7
  bdf_rate_tolerance: 3e-5
  bdf_max_step: 50 ms
  bdf_max_order: 2
  bdf_events: on
  rk4_step: 1 ms
  thesis_off_flange_step: 1 ms
  thesis_on_flange_step: 0.25 ms
