# The user's design car (issue 18): the radial (steered) truck of radial.yaml with the
# friction secondary of Table 2 sticking (coulomb.yaml: wedges, warp and centre bowl with
# their pre-sliding stiffnesses), constant-contact side bearings, Kalker's creep at the
# patch (a design case, not a thesis reproduction), the track's twist and the dynamic
# load transfer. Otherwise as radial.yaml. The friction-design study searches its
# interaxle and primary stiffnesses and its breakouts together.
name: radial truck with friction elements, 2.5 degree curve entry

vehicle:
  wheelset:
    # DECIDED: +20 % for the steering arms carried on the axles (the task's statement).
    mass: "91.92 slug"                # m_W = 1.2 x 76.6
    spin_inertia: "53.1 slug*ft^2"    # I_WY, Table 1
    yaw_inertia: "538.2 slug*ft^2"    # I_WZ = 1.2 x 448.5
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
    # DECIDED (issue 18): the carbody twists. No published freight-car torsional stiffness
    # was found; 3e7 N m/rad between the bolsters is an estimate of an open-top hopper's
    # (G J / 2L of its side sills and sheets), the kind of car this empty hopper is. With a
    # rigid body this car lifts its lead wheel at 1.92 s in the entry spiral: the stuck
    # vertical wedges add up to their 15.6 kN breakouts to the springs' twist moment
    # (results/thesis, spiral-twist). Set your car's.
    torsional_stiffness: "3e7 N*m/rad"
  # DECIDED (representative, not from the thesis): elastomeric adapter pads of about
  # 40 kip/in in shear each way, the order of published steered-truck pads, soften the
  # primary by two orders; the arms give a shear stiffness of 100 kip/in between the
  # axles, for stability, and a bending stiffness well below the conventional truck's warp
  # stiffness (4.0e6 ft-lb/rad), so that the wheelsets can align radially.
  primary:                            # per bearing
    longitudinal_stiffness: "480000.0 lbf/ft"    # k_PX, 40 kip/in
    longitudinal_damping: "0.0 lbf*s/ft"
    lateral_stiffness: "480000.0 lbf/ft"         # k_PY, 40 kip/in
    lateral_damping: "0.0 lbf*s/ft"
  interaxle:
    shear_stiffness: "1200000.0 lbf/ft"          # k_S, 100 kip/in
    bending_stiffness: "1000000.0 lbf*ft/rad"    # k_B
  secondary:
    type: coulomb
    lateral_stiffness: "61932.0 lbf/ft"        # k_SY, Table 2, per side
    vertical_stiffness: "257150.0 lbf/ft"      # k_SZ, Table 2, per side
    # Table 2 prints the unit "LB/FT", but k_W is a torsional stiffness (Table 1: FT-LB/RAD).
    warp_stiffness: "3729000.0 lbf*ft/rad"     # k_W, Table 2
    # DECIDED: Table 2 gives no k_CP and the listing reads none for ISUSP = 1 (FORTRAN
    # leaves it zero): the centre plate is friction only.
    centreplate_stiffness: "0.0 lbf*ft/rad"
    lateral_breakout: "3669.0 lbf"             # F_Y0, Table 2, per side
    vertical_breakout: "3500.0 lbf"            # F_Z0, Table 2, per side
    warp_breakout: "4687.0 lbf*ft"             # T_W0, Table 2
    centreplate_breakout: "606.0 lbf*ft"       # T_CP0, Table 2
    # DECIDED: the band widths DEL1-DEL4 of Fig. 2.14b are not given. Each makes the
    # friction element, while sticking, a damper of breakout/band, several times the
    # viscous equivalent of Table 1 (lateral 5.8x, vertical 23x, warp 50x, centre plate
    # 25x), so that stick is stiff against slip; and the rate breakout/(band x inertia
    # moved) stays below about 1/DT1 so that the thesis's RK4 at 1 ms remains stable.
    lateral_band: "0.05 ft/s"                  # DEL1 (mass: truck + wheelsets, 201 slug)
    vertical_band: "0.02 ft/s"                 # DEL4 (carbody roll)
    warp_band: "0.01 rad/s"                    # DEL3 (2 m_S d^2 + I_BZ = 686 slug ft^2)
    centreplate_band: "0.01 rad/s"             # DEL2
    # DECIDED (issue 18): the elements stick (suspension.hpp: an elasto-plastic contact
    # with its own deflection). No published pre-sliding stiffness of a friction wedge or
    # a centre bowl was found; each is its breakout over one slip before gross sliding,
    # 0.25 mm at the rubbing faces for all four, taken to include the compliance of the
    # wedge, its column wear plate and spring seat (dry steel contacts alone slip some tens
    # of micrometres before sliding). The lever arms: d = 1 m for warp (the wedges at the
    # sideframes), 2/3 of a 7 in bowl radius for the centre plate (uniform pressure on a
    # flat 14 in bowl, US Navy P-301 lists 12, 14 and 16 in bowls). The stiffnesses are 70
    # (lateral) to 250 (vertical) times the spring nests' and 5 times Table 2's warp
    # stiffness: a stuck truck is a stiff truck. `truckopt calibrate` fits them to traces.
    lateral_presliding_stiffness: "6.53e7 N/m"       # 16.32 kN / 0.25 mm
    vertical_presliding_stiffness: "6.23e7 N/m"      # 15.57 kN / 0.25 mm
    warp_presliding_stiffness: "2.54e7 N*m/rad"      # 6355 N m / (0.25 mm / 1 m)
    centreplate_presliding_stiffness: "3.90e5 N*m/rad"  # 821.6 N m / (0.25 mm / 0.1185 m)
  # DECIDED (issue 18): constant-contact side bearings, as North American cars carry them.
  # Preload 4,500 lbf each, the middle of Miner's TCC-III-LT range (3,000-8,000 lbf at 5/8 in
  # travel, minerent.com) and below AAR M-948's cap (85 % of a quarter of this 35.5 kip
  # empty body: 7,540 lbf). No published cap-to-wear-plate friction coefficient was found:
  # 0.3, steel on steel as a wedge on a steel column wear plate (EP 1186505: "approximately
  # 0.30"). Half spacing 25 in (the side bearings 50 in apart), not found published either.
  # Their friction moment, 2 x 0.3 x 4,500 lbf x 25 in = 5,625 lbf ft, is 9 times the
  # centre bowl's 606.
  side_bearing:
    preload: "4500 lbf"
    friction_coefficient: 0.3
    half_spacing: "25 in"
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
    # DECIDED: mu is not given. 0.5 is dry rail, the value the FRA uses in its Nadal
    # limit (49 CFR 238 Appendix C); it is the conservative choice for flange forces.
    friction_coefficient: 0.5
    # DECIDED: k_T, b_T are not given (Fig. 2.18 is lost). A wood-tie track deflects its
    # rail head about 0.16 in under a 20 kip flange load: 125 kip/in = 1.5e6 lbf/ft per
    # wheel. The damping gives a rail time constant b_T/k_T of 11 ms, in the range of
    # ballasted track models (about 240 kN s/m per rail seat group).
    rail_lateral_stiffness: "1500000.0 lbf/ft"  # k_T
    rail_lateral_damping: "16000.0 lbf*s/ft"    # b_T

# DECIDED: the thesis's tables (Heller and Law) are lost; this is a new AAR-style 1:20
# tapered freight wheel on a new AREMA-style rail head, generated by rigid contact.
# The model as the design decides it (freight_car.hpp, ModelOptions): the twist of the
# spirals reaches the wheels through the secondary's actual forces.
model:
  track_twist: "on"
  load_transfer: dynamic

# DECIDED: its critical speed searched up to 90 m/s (200 mph, far past any freight train):
# the radial truck's stable designs run past the default 60 m/s, where the front of
# results/friction-design would otherwise stop at the range's end. 18 speeds scanned (5 m/s
# apart) before bisecting.
stability:
  speed_high: "90 m/s"
  scan_points: 18

contact:
  type: new_freight_wheel
  # DECIDED (issue 17): elastic multi-point contact, each wheel on its own rail, Hertz
  # patches at every gap minimum (model/README.md); the thesis's rigid table is
  # `model: rigid-table`. Steel E = 210 GPa, nu = 0.28 (Iwnicki (ed.), Handbook of Railway
  # Vehicle Dynamics, 2006, ch. 4). The pair stays the built-in new 1:20 wheel on the
  # 10 in crown head: the AAR-1B / 136RE pair (type aar1b_136re) is built in too, but its
  # throat and gauge-corner radii could not be verified from published drawings
  # (model/README.md), and this pair keeps the catalog comparable with the thesis runs.
  model: elastic
  youngs_modulus: "210e9 Pa"
  poisson_ratio: 0.28
  wheel_radius: "18 in"        # 36 in wheel of a 100-ton car
  taper: 0.05                  # 1:20
  flange_angle: "75 deg"       # AAR flank angle
  flange_height: "1 in"        # above the tape line
  throat_radius: "0.75 in"
  flange_clearance: "0.375 in" # each side, at the gauge line, wheelset centred
  track_gauge: "56.5 in"       # standard gauge
  gauge_depth: "0.625 in"      # gauge measured 5/8 in below the top of rail
  rail_head_width: "2.9375 in" # 136RE head, 2 15/16 in
  rail_crown_radius: "10 in"
  rail_corner_radius: "0.5 in"
  table_step: "0.05 mm"
  table_half_range: "1 in"     # cut short where the contact reaches the flange top
  flange_contact_angle: "15 deg"  # "on the flange" above this (the tread is 2.9 deg)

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
  # radial case's 3e-5. With friction elements that stick and slip, the integrator's noise
  # reaches the optimiser's objective: at 3e-5 the 2.5 degree curve's wear work moved by
  # up to 0.9 % for a change of 1e-8 in one breakout, and sat 0.26 % below the converged
  # value; at 1e-6 it moves by 0.01 % and sits within 0.01 %, for 1.4 times the time
  # (bench/README.md, fifth pass).
  bdf_relative_tolerance: 1e-6
  bdf_displacement_tolerance: 1e-8   # m or rad
  bdf_rate_tolerance: 1e-6           # m/s or rad/s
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
