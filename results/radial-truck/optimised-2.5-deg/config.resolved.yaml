# Every parameter of this run, in SI units; this file can be run again.
name: The optimised design of study 'radial truck for curving, critical speed above 35 m/s' on its first scenario (radial truck 2.5 degree curve entry, viscous secondary) (with track.degree_of_curve=2.5 deg)
vehicle:
  wheelset:
    mass: 1341.471558
    spin_inertia: 71.99393306
    yaw_inertia: 729.7012198
    half_contact_spacing: 0.749808
  truck:
    sideframe_mass: 350.2536705
    sideframe_yaw_inertia: 105.2114728
    bolster_mass: 526.839896
    bolster_roll_inertia: 242.1490856
    bolster_yaw_inertia: 242.1490856
    half_wheelbase: 0.85344
    half_sideframe_spacing: 0.9906
    sideframe_cg_height: 0.2511552
    bolster_cg_height: 0.2511552
  carbody:
    mass: 16082.48104
    roll_inertia: 17625.63333
    yaw_inertia: 317261.3999
    torsional_stiffness: 0
    cg_height: 0.9125712
    hinge_height: 0.9125712
    half_truck_spacing: 5.66928
  primary:
    longitudinal_stiffness: 1459390.31
    longitudinal_damping: 0
    lateral_stiffness: 385837873.4
    lateral_damping: 0
  interaxle:
    shear_stiffness: 1466126.447
    bending_stiffness: 13558.17948
  secondary:
    type: viscous
    wedge_damping: constant
    lateral_stiffness: 350253.6705
    vertical_stiffness: 3879059.401
    warp_stiffness: 5438185.791
    centreplate_stiffness: 67.79089742
    lateral_damping: 184539.9026
    vertical_damping: 110723.9416
    warp_damping: 12633.51164
    centreplate_damping: 3266.165438
  side_bearing:
    preload: 0
    friction_coefficient: 0
    half_spacing: 0
  wheel_rail:
    creep_lateral: 4424512.594
    creep_lateral_spin: 6246.253288
    creep_spin: 32.10978224
    creep_longitudinal: 5128799.522
    creep_reduction: 1
    friction_coefficient: 0.5
    rail_lateral_stiffness: 21890854.41
    rail_lateral_damping: 233502.447
    creep_convention: thesis
contact:
  type: new_freight_wheel
  model: elastic
  youngs_modulus: 2.1e+11
  poisson_ratio: 0.28
  patch_fade_depth: 2e-06
  flange_contact_angle: 0.2617993878
  wheel_radius: 0.4572
  taper: 0.05
  flange_angle: 1.308996939
  flange_height: 0.0254
  throat_radius: 0.01905
  flange_clearance: 0.009525
  track_gauge: 1.4351
  gauge_depth: 0.015875
  rail_head_width: 0.0746125
  rail_crown_radius: 0.254
  rail_corner_radius: 0.0127
  table_step: 5e-05
  table_half_range: 0.0254
track:
  tangent_length: 3.048
  spiral_length: 45.72
  curve_length: 152.4
  radius: 698.6055611
  superelevation: 0.03390136774
run:
  speed: 15.24
  duration: 6
  output_interval: 0.001
  integrator: bdf
  rk4_step: 0.001
  thesis_off_flange_step: 0.001
  thesis_on_flange_step: 0.00025
  relative_tolerance: 1e-06
  absolute_tolerance: 1e-09
  max_step: 0.01
  bdf_relative_tolerance: 3e-05
  bdf_displacement_tolerance: 3e-07
  bdf_rate_tolerance: 3e-05
  bdf_max_step: 0.05
  bdf_max_order: 2
  bdf_events: on
model:
  track_twist: off
  load_transfer: quasi_static
stability:
  linearisation_profile: table_slopes
  method: linear
  track_class: 5
  track_seed: 1
  speed_low: 5
  speed_high: 60
  scan_points: 12
  conicity_amplitude: 0.003
  friction_velocity: 0.05
  friction_angular_velocity: 0.01
  disturbance: 0.006
  run_duration: 8
  window: 2
  window_distance: 50
  limit_cycle_amplitude: 0.0005
  limit_cycle_persistence: 0.9
  speed_tolerance: 0.1
  ramp_deceleration: 0.5
initial:
  state: [0, 0, 0, 0, 0.000185997323, 5.145258137e-05, -5.145258137e-05, 0, 0, 0, 0, 0.000185997323, 5.145258137e-05, -5.145258137e-05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.000185997323, 5.145258137e-05, -5.145258137e-05, 0, 0, 0, 0, 0.000185997323, 5.145258137e-05, -5.145258137e-05, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
