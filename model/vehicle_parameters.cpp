#include "vehicle_parameters.hpp"

namespace truckopt {

std::string VehicleParameter::path() const {
  return std::string("vehicle.") + section + "." + key;
}

#define TRUCKOPT_PARAMETER_ONLY(section, key, dimension, domain, member, only)                 \
  VehicleParameter {                                                                           \
    section, key, dimension, Domain::domain, SecondaryVariant::only,                           \
        [](const VehicleParams& p) { return p.member; }, [](VehicleParams& p, double v) { p.member = v; } \
  }
#define TRUCKOPT_PARAMETER(section, key, dimension, domain, member) \
  TRUCKOPT_PARAMETER_ONLY(section, key, dimension, domain, member, any)

const std::vector<VehicleParameter>& vehicle_parameters() {
  static const std::vector<VehicleParameter> table = {
      TRUCKOPT_PARAMETER("wheelset", "mass", dim::mass, positive, wheelset_mass),
      TRUCKOPT_PARAMETER("wheelset", "spin_inertia", dim::inertia, positive, wheelset_spin_inertia),
      TRUCKOPT_PARAMETER("wheelset", "yaw_inertia", dim::inertia, positive, wheelset_yaw_inertia),
      TRUCKOPT_PARAMETER("wheelset", "half_contact_spacing", dim::length, positive, half_contact_spacing),
      TRUCKOPT_PARAMETER("truck", "sideframe_mass", dim::mass, positive, sideframe_mass),
      TRUCKOPT_PARAMETER("truck", "sideframe_yaw_inertia", dim::inertia, positive, sideframe_yaw_inertia),
      TRUCKOPT_PARAMETER("truck", "bolster_mass", dim::mass, positive, bolster_mass),
      TRUCKOPT_PARAMETER("truck", "bolster_roll_inertia", dim::inertia, positive, bolster_roll_inertia),
      TRUCKOPT_PARAMETER("truck", "bolster_yaw_inertia", dim::inertia, positive, bolster_yaw_inertia),
      TRUCKOPT_PARAMETER("truck", "half_wheelbase", dim::length, positive, half_wheelbase),
      TRUCKOPT_PARAMETER("truck", "half_sideframe_spacing", dim::length, positive, half_sideframe_spacing),
      TRUCKOPT_PARAMETER("truck", "sideframe_cg_height", dim::length, non_negative, sideframe_cg_height),
      TRUCKOPT_PARAMETER("truck", "bolster_cg_height", dim::length, non_negative, bolster_cg_height),
      TRUCKOPT_PARAMETER("carbody", "mass", dim::mass, positive, carbody_mass),
      TRUCKOPT_PARAMETER("carbody", "roll_inertia", dim::inertia, positive, carbody_roll_inertia),
      TRUCKOPT_PARAMETER("carbody", "yaw_inertia", dim::inertia, positive, carbody_yaw_inertia),
      TRUCKOPT_PARAMETER("carbody", "cg_height", dim::length, non_negative, carbody_cg_height),
      TRUCKOPT_PARAMETER("carbody", "hinge_height", dim::length, non_negative, hinge_height),
      TRUCKOPT_PARAMETER("carbody", "half_truck_spacing", dim::length, positive, half_truck_spacing),
      TRUCKOPT_PARAMETER("primary", "longitudinal_stiffness", dim::stiffness, non_negative, primary_longitudinal.stiffness),
      TRUCKOPT_PARAMETER("primary", "longitudinal_damping", dim::damping, non_negative, primary_longitudinal.damping),
      TRUCKOPT_PARAMETER("primary", "lateral_stiffness", dim::stiffness, non_negative, primary_lateral.stiffness),
      TRUCKOPT_PARAMETER("primary", "lateral_damping", dim::damping, non_negative, primary_lateral.damping),
      TRUCKOPT_PARAMETER("interaxle", "shear_stiffness", dim::stiffness, non_negative, interaxle_shear_stiffness),
      TRUCKOPT_PARAMETER("interaxle", "bending_stiffness", dim::moment, non_negative, interaxle_bending_stiffness),
      TRUCKOPT_PARAMETER("secondary", "lateral_stiffness", dim::stiffness, non_negative, secondary_lateral.stiffness),
      TRUCKOPT_PARAMETER("secondary", "vertical_stiffness", dim::stiffness, non_negative, secondary_vertical.stiffness),
      TRUCKOPT_PARAMETER("secondary", "warp_stiffness", dim::moment, non_negative, warp.stiffness),
      TRUCKOPT_PARAMETER("secondary", "centreplate_stiffness", dim::moment, non_negative, centreplate.stiffness),
      TRUCKOPT_PARAMETER_ONLY("secondary", "lateral_damping", dim::damping, non_negative, secondary_lateral.damping, viscous),
      TRUCKOPT_PARAMETER_ONLY("secondary", "vertical_damping", dim::damping, non_negative, secondary_vertical.damping, viscous),
      TRUCKOPT_PARAMETER_ONLY("secondary", "warp_damping", dim::rotational_damping, non_negative, warp.damping, viscous),
      TRUCKOPT_PARAMETER_ONLY("secondary", "centreplate_damping", dim::rotational_damping, non_negative, centreplate.damping, viscous),
      TRUCKOPT_PARAMETER_ONLY("secondary", "lateral_breakout", dim::force, non_negative, secondary_lateral.breakout, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "vertical_breakout", dim::force, non_negative, secondary_vertical.breakout, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "warp_breakout", dim::moment, non_negative, warp.breakout, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "centreplate_breakout", dim::moment, non_negative, centreplate.breakout, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "lateral_band", dim::speed, positive, secondary_lateral.band, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "vertical_band", dim::speed, positive, secondary_vertical.band, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "warp_band", dim::angular_rate, positive, warp.band, coulomb),
      TRUCKOPT_PARAMETER_ONLY("secondary", "centreplate_band", dim::angular_rate, positive, centreplate.band, coulomb),
      TRUCKOPT_PARAMETER("wheel_rail", "creep_lateral", dim::force, non_negative, creep.lateral),
      TRUCKOPT_PARAMETER("wheel_rail", "creep_lateral_spin", dim::moment, non_negative, creep.lateral_spin),
      TRUCKOPT_PARAMETER("wheel_rail", "creep_spin", dim::moment_length, non_negative, creep.spin),
      TRUCKOPT_PARAMETER("wheel_rail", "creep_longitudinal", dim::force, non_negative, creep.longitudinal),
      TRUCKOPT_PARAMETER("wheel_rail", "friction_coefficient", dim::none, non_negative, friction_coefficient),
      TRUCKOPT_PARAMETER("wheel_rail", "rail_lateral_stiffness", dim::stiffness, non_negative, rail_lateral_stiffness),
      TRUCKOPT_PARAMETER("wheel_rail", "rail_lateral_damping", dim::damping, non_negative, rail_lateral_damping),
  };
  return table;
}
#undef TRUCKOPT_PARAMETER
#undef TRUCKOPT_PARAMETER_ONLY

const VehicleParameter* find_vehicle_parameter(const std::string& path) {
  for (const VehicleParameter& p : vehicle_parameters())
    if (path == p.path()) return &p;
  return nullptr;
}

SecondaryVariant secondary_variant(const VehicleParams& p) {
  return p.secondary_lateral.breakout > 0 || p.secondary_vertical.breakout > 0 || p.warp.breakout > 0 ||
                 p.centreplate.breakout > 0
             ? SecondaryVariant::coulomb
             : SecondaryVariant::viscous;
}

}  // namespace truckopt
