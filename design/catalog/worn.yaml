# The thesis's baseline car and curve with the wheel/rail pair of a worn wheel on a worn
# rail (the thesis's Fig. 2.11 case, whose table is lost) from measured profiles; otherwise
# as baseline.yaml: the unloaded hopper car of Table 1, viscous secondary, 10 ft of
# tangent, a 150 ft spiral into a 2.5 degree curve, at the curve's balancing speed of
# 50 ft/s, all bodies centred.
# Values are in the thesis's own US customary units so that they can be checked against
# Table 1; every value the thesis does not give is marked DECIDED with its reason
# (see also model/README.md, "Values lost or not given").
name: worn wheel on worn rail, 2.5 degree curve entry, viscous secondary

vehicle:
  wheelset:
    mass: "76.6 slug"                 # m_W, Table 1
    spin_inertia: "53.1 slug*ft^2"    # I_WY, Table 1
    yaw_inertia: "448.5 slug*ft^2"    # I_WZ, Table 1 (also the roll inertia, A.6)
    half_contact_spacing: "2.46 ft"   # a, Table 1
  truck:
    sideframe_mass: "24.0 slug"       # m_S, Table 1, each sideframe
    sideframe_yaw_inertia: "77.6 slug*ft^2"  # I_SZ, Table 1
    bolster_mass: "36.1 slug"         # m_B, Table 1
    bolster_roll_inertia: "178.6 slug*ft^2"  # I_BX, Table 1
    bolster_yaw_inertia: "178.6 slug*ft^2"   # I_BZ, Table 1
    half_wheelbase: "2.8 ft"          # b, Table 1
    half_sideframe_spacing: "3.25 ft" # d, Table 1
    sideframe_cg_height: "0.824 ft"   # h_S, Table 1
    # DECIDED: the scan shows the four heights as ".824, .824, 2.994, 2.994" under garbled
    # symbols; read in the listing's order (HS, HB, HC, HT) the second is h_B. A bolster
    # centre of gravity 9.9 in above the axle fits a 36 in wheel and a centre plate about
    # 25 in above the rail.
    bolster_cg_height: "0.824 ft"     # h_B
  carbody:
    mass: "1102.0 slug"               # m_C, Table 1
    roll_inertia: "13000.0 slug*ft^2" # I_CX, Table 1
    yaw_inertia: "234000.0 slug*ft^2" # I_CZ, Table 1
    # DECIDED: h_C = 2.994 ft puts the empty hopper's centre of gravity 5.3 ft (64 in)
    # above the rail, usual for an empty covered hopper.
    cg_height: "2.994 ft"             # h_C, above the bolster
    # DECIDED: h_T = h_C: the hinge point is only the point whose lateral motion is the
    # state y_C; with h_T = h_C it is the carbody's centre of gravity.
    hinge_height: "2.994 ft"          # h_T, above the bolster
    half_truck_spacing: "18.6 ft"     # L, Table 1
  primary:                            # per bearing; the three-piece truck's roller bearings
    longitudinal_stiffness: "38000000.0 lbf/ft"  # k_PX, Table 1
    longitudinal_damping: "0.0 lbf*s/ft"         # d_PX, Table 1
    lateral_stiffness: "29000000.0 lbf/ft"       # k_PY, Table 1
    lateral_damping: "0.0 lbf*s/ft"              # d_PY, Table 1
  interaxle:
    shear_stiffness: "0.0 lbf/ft"     # k_S, Table 1: conventional truck
    bending_stiffness: "0.0 lbf*ft/rad"  # k_B, Table 1
  secondary:
    type: viscous
    lateral_stiffness: "24000.0 lbf/ft"        # k_SY, Table 1, per side
    vertical_stiffness: "265800.0 lbf/ft"      # k_SZ, Table 1, per side
    warp_stiffness: "4011000.0 lbf*ft/rad"     # k_W, Table 1, per truck
    centreplate_stiffness: "50.0 lbf*ft/rad"   # k_CP, Table 1, per truck
    lateral_damping: "12645.0 lbf*s/ft"        # d_SY, Table 1
    vertical_damping: "7587.0 lbf*s/ft"        # d_SZ, Table 1
    warp_damping: "9318.0 lbf*ft*s/rad"        # d_W, Table 1
    centreplate_damping: "2409.0 lbf*ft*s/rad" # d_CP, Table 1
  wheel_rail:
    creep_lateral: "994670.0 lbf"         # f11, Table 1, per wheel
    creep_lateral_spin: "4607.0 lbf*ft"   # f12, Table 1
    # DECIDED: f22 is lost in the scan. Kalker's theory (f11 = G c^2 C22, f33 = G c^2 C11,
    # f12 = G c^3 C23, f22 = G c^4 C33) with his Table E.3 at Poisson ratio 0.25: f33/f11
    # = 1.159 gives a/b = 0.716 (C22 = 3.301, C23 = 1.158, C33 = 1.479); f11 then gives
    # G c^2 = 301,333 lb and f12 gives c = 0.01321 ft (G = 82.7 GPa, steel: consistent).
    # f22 = G c^2 * c^2 * C33 = 77.7 ft^2 lb.
    creep_spin: "77.7 lbf*ft^2"           # f22
    creep_longitudinal: "1153000.0 lbf"   # f33, Table 1
    # DECIDED (issue 18): Kalker's coefficients at each Hertzian patch, unreduced: British
    # Rail's full-scale tests found measured coefficients "vary little from the full
    # theoretical values except where the coefficient of friction falls below 0.15"
    # (Harvey and McKee, "Measured force-creepage relationships and their use in vehicle
    # response calculations", Vehicle System Dynamics); Polach's dry-rail parameters keep
    # the full initial slope, k_A = 1.0, wet rail 0.3 (Polach, Wear 258 (2005) 992-1000).
    # See model/README.md, "Creep level".
    creep_convention: patch
    creep_reduction: 1.0
    # DECIDED: mu is not given. 0.5 is dry rail, the value the FRA uses in its Nadal
    # limit (49 CFR 238 Appendix C); it is the conservative choice for flange forces.
    friction_coefficient: 0.5
    # DECIDED: k_T, b_T are not given (Fig. 2.18 is lost). A wood-tie track deflects its
    # rail head about 0.16 in under a 20 kip flange load: 125 kip/in = 1.5e6 lbf/ft per
    # wheel. The damping gives a rail time constant b_T/k_T of 11 ms, in the range of
    # ballasted track models (about 240 kN s/m per rail seat group).
    rail_lateral_stiffness: "1500000.0 lbf/ft"  # k_T
    rail_lateral_damping: "16000.0 lbf*s/ft"    # b_T

# The worn wheel on worn rail case: a wheel measured on a North American heavy-haul
# railway after high mileage on the high (outer) rail measured at the same site (courtesy
# of Kevin Oldknow, smoothed; CONTACT project of E.A.H. Vollebregt and J.J. Kalker,
# Apache-2.0). The files stay in ../shared beside the repository; profiles_dir is relative
# to this file (design/catalog), as every path of a case is to its file, and `truckopt
# catalog worn` prints it absolute. Elsewhere, --set contact.profiles_dir=/path/to/profiles
# (relative to the working directory). Both rails are taken as the measured high
# rail (the table generator places one rail profile, mirrored).
contact:
  type: profiles
  # DECIDED (issue 17): elastic multi-point contact (model/README.md); `model:
  # rigid-table` for the thesis's table. Steel E = 210 GPa, nu = 0.28 (Iwnicki (ed.),
  # Handbook of Railway Vehicle Dynamics, 2006, ch. 4).
  model: elastic
  youngs_modulus: "210e9 Pa"
  poisson_ratio: 0.28
  profiles_dir: "../../../shared/data/profiles"
  wheel: worn_high_mileage.prw
  rail: site_b_hr.prr
  # The wheel file's origin is its flange back (its outline starts 3.9 mm further in, at
  # the rounded back corner; the tape circle lies 70 mm from the origin).
  wheel_flange_back: "0 mm"
  # DECIDED: the rail file does not say which side faces the gauge. Placed with +y toward
  # the gauge, the pair has an equivalent conicity of 0.115 and flange contact from 8.3 mm;
  # with -y (whose flatter, 77 degree face looks like gauge-face wear) the worn wheel runs
  # on its false flange, with a negative conicity and no flange contact within 16 mm.
  # +y gives the behaviour of a high rail under a flanging wheel.
  rail_gauge_side: positive
  placement: na-freight        # 56.5 in gauge at 5/8 in, 1:40 cant, 53 in back to back,
                               # tape line 2 3/4 in from the flange back, 36 in wheels
  table_step: "0.05 mm"
  table_half_range: "25 mm"    # cut short where the contact folds or climbs
  flange_contact_angle: "15 deg"

track:
  tangent_length: "10 ft"
  spiral_length: "150 ft"
  curve_length: "500 ft"
  degree_of_curve: "2.5 deg"   # chord definition: R = 50 ft / sin(1.25 deg) = 2292 ft

run:
  speed: "50 ft/s"             # the balancing speed of the curve: superelevation follows
  cant_deficiency: "0 deg"
  # 6 s: the trailing truck (37.2 ft behind the lead) leaves the spiral at 3.9 s; the rest
  # shows the settling in the body of the curve.
  duration: "6 s"
  output_interval: "1 ms"
  integrator: bdf   # see the bdf_ tolerances below
  relative_tolerance: 1e-6
  absolute_tolerance: 1e-9
  max_step: "10 ms"
  # The stiff integrator; see model/README.md, "Integrators". DECIDED: tighter than the
  # baseline's: at 3e-4 this case's small peak angles of attack were up to 4.6 % off RK4
  # at 1e-5 s; at 3e-5 within 0.62 % (bench/integrator_accuracy --case).
  bdf_relative_tolerance: 3e-5
  bdf_displacement_tolerance: 3e-7   # m or rad
  bdf_rate_tolerance: 3e-5           # m/s or rad/s
  bdf_max_step: "50 ms"
  bdf_max_order: 2
  bdf_events: "on"                   # restart at flange onsets and track section boundaries
  # DECIDED: the thesis's DT1, DT2 are not given. The stiffest mode off the flange is the
  # longitudinal creep damping of the spin perturbation (2 r0^2 f33 / (V I_WY) = 1600/s at
  # 50 ft/s), which RK4 integrates stably up to 2.78/1600 = 1.7 ms; 1 ms keeps a margin.
  # On the flange the contact and rail stiffen further; a quarter of it.
  rk4_step: "1 ms"
  thesis_off_flange_step: "1 ms"
  thesis_on_flange_step: "0.25 ms"
