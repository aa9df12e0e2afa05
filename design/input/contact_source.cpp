#include "input/contact_source.hpp"

#include <cmath>

#include <fmt/format.h>

#include "contact/north_american_profiles.hpp"
#include "contact/profiles.hpp"
#include "contact/rigid_contact.hpp"
#include "input/config_error.hpp"
#include "input/contact_table_io.hpp"
#include "input/geometry_cache.hpp"
#include "input/profile_io.hpp"
#include "input/profile_table.hpp"

namespace truckopt {
namespace {

std::string in_dir(const std::string& dir, const std::string& file) {
  if (dir.empty() || (!file.empty() && file[0] == '/')) return file;
  return dir + "/" + file;
}

// Everything the table depends on, numbers to 17 digits: equal keys, equal tables.
// (flange_contact_angle is not among them: it is applied when the car is built.)
std::string spec_key(const ContactSpec& c) {
  const WheelsetPlacement& p = c.placement;
  std::string key = c.type + "|";
  if (c.type == "table") return key + c.file;
  const std::string placement =
      fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", p.track_gauge, p.gauge_depth, p.rail_cant,
                  p.back_to_back, p.tape_circle_distance, p.nominal_rolling_radius);
  if (c.type == "aar1b_136re")
    key += placement;
  else if (c.type == "profiles")
    key += in_dir(c.profiles_dir, c.wheel_file) + "|" + in_dir(c.profiles_dir, c.rail_file) + "|" +
           c.rail_gauge_side + "|" + placement + "|" +
           (c.wheel_flange_back ? fmt::format("{:.17g}", *c.wheel_flange_back) : "end");
  else
    key += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}",
                       c.wheel_radius, c.taper, c.flange_angle, c.flange_height, c.throat_radius,
                       c.flange_clearance, c.track_gauge, c.gauge_depth, c.rail_head_width,
                       c.rail_crown_radius, c.rail_corner_radius);
  return key + "|" + fmt::format("{:.17g},{:.17g}", c.table_step, c.table_half_range);
}

// The profile files and placement a "profiles" spec names.
ProfilePair profile_pair(const ContactSpec& c) {
  ProfilePair pair;
  pair.wheel_file = in_dir(c.profiles_dir, c.wheel_file);
  pair.rail_file = in_dir(c.profiles_dir, c.rail_file);
  pair.rail_gauge_side = c.rail_gauge_side == "positive" ? GaugeSide::positive_y : GaugeSide::negative_y;
  pair.placement = c.placement;
  pair.wheel_flange_back = c.wheel_flange_back;
  return pair;
}

ContactTableData solve_profiles(const ContactSpec& c) {
  ProfilePair pair = profile_pair(c);
  pair.options.step = c.table_step;
  pair.options.max_shift = c.table_half_range;
  try {
    return build_profile_table(pair).table.data;
  } catch (const ProfileFormatError& e) {
    throw ConfigError(e.what());
  } catch (const std::exception& e) {
    throw ConfigError("contact: " + std::string(e.what()));
  }
}

struct NewFreightPair {
  NewWheelShape wheel;
  NewRailShape rail;
};

NewFreightPair new_freight_pair(const ContactSpec& c) {
  NewRailShape rail;
  rail.gauge_face_position = 0.5 * c.track_gauge;
  rail.head_width = c.rail_head_width;
  rail.crown_radius = c.rail_crown_radius;
  rail.corner_radius = c.rail_corner_radius;
  NewWheelShape wheel;
  wheel.tape_line_radius = c.wheel_radius;
  wheel.taper = c.taper;
  wheel.flange_angle = c.flange_angle;
  wheel.flange_height = c.flange_height;
  wheel.throat_radius = c.throat_radius;
  // Tape line over the crown point whose slope equals the taper: the centred wheelset
  // then rolls on its tape-line radius.
  wheel.tape_line_position = rail.gauge_face_position + 0.5 * rail.head_width -
                             rail.crown_radius * std::sin(std::atan(c.taper));
  wheel.flank_position = flank_position_for_clearance(wheel, rail, c.flange_clearance, c.gauge_depth);
  return {wheel, rail};
}

ContactTableData solve_new_freight_wheel(const ContactSpec& c) {
  const auto [wheel, rail] = new_freight_pair(c);
  RigidContactOptions opt;
  opt.step = c.table_step;
  opt.max_shift = c.table_half_range;
  try {
    ContactTableData d = solve_rigid_contact(NewWheelProfile(wheel), NewRailProfile(rail), opt).data;
    d.source = "new freight wheel on new rail (analytic)";
    return d;
  } catch (const std::exception& e) {
    throw ConfigError(std::string("contact: ") + e.what());
  }
}

// The AAR-1B-shaped wheel on new 136RE canted on the track (north_american_profiles.hpp),
// each placed by the spec's placement.
ContactTableData solve_aar1b_136re(const ContactSpec& c) {
  RigidContactOptions opt;
  opt.step = c.table_step;
  opt.max_shift = c.table_half_range;
  try {
    ContactTableData d = solve_rigid_contact(aar1b_wheel(c.placement), rail_136re(c.placement), opt).data;
    d.source = "AAR-1B wheel on 136RE rail canted 1:40 (analytic)";
    return d;
  } catch (const std::exception& e) {
    throw ConfigError(std::string("contact: ") + e.what());
  }
}

ContactTableData solve_table(const ContactSpec& c) {
  if (c.type == "profiles") return solve_profiles(c);
  if (c.type == "aar1b_136re") return solve_aar1b_136re(c);
  return solve_new_freight_wheel(c);
}

// The files a spec's geometry is read from (their contents join the cache key).
std::vector<std::string> profile_files(const ContactSpec& c) {
  if (c.type != "profiles") return {};
  const ProfilePair pair = profile_pair(c);
  return {pair.wheel_file, pair.rail_file};
}

std::string elastic_key(const ContactSpec& spec) {
  return spec_key(spec) +
         fmt::format("|{:.17g},{:.17g},{:.17g}", spec.youngs_modulus, spec.poisson_ratio, spec.patch_fade_depth);
}

std::shared_ptr<const WheelRailSide> solve_elastic(const ContactSpec& c) {
  ElasticContactOptions opt;
  opt.steel = {c.youngs_modulus, c.poisson_ratio};
  opt.fade_depth = c.patch_fade_depth;
  try {
    if (c.type == "profiles") {
      const PlacedProfiles placed = place_profile_pair(profile_pair(c));
      return std::make_shared<const WheelRailSide>(placed.wheel, placed.rail, opt);
    }
    if (c.type == "aar1b_136re")
      return std::make_shared<const WheelRailSide>(aar1b_wheel(c.placement), rail_136re(c.placement), opt);
    if (c.type == "new_freight_wheel") {
      const auto [wheel, rail] = new_freight_pair(c);
      return std::make_shared<const WheelRailSide>(NewWheelProfile(wheel), NewRailProfile(rail), opt);
    }
  } catch (const ProfileFormatError& e) {
    throw ConfigError(e.what());
  } catch (const std::exception& e) {
    throw ConfigError("contact: " + std::string(e.what()));
  }
  throw ConfigError("contact: the elastic contact needs profiles, not a table file");
}

}  // namespace

// Solved tables and elastic geometry come through the disk cache (geometry_cache.hpp):
// bytes that do not read back (which an intact entry never gives) are built afresh.
ContactTableData build_contact_table(const ContactSpec& c) {
  if (c.type == "table") return read_contact_table_csv(c.file);
  ContactTableData d;
  if (from_bytes(cached_geometry("rigid table|" + spec_key(c), profile_files(c), [&] { return to_bytes(solve_table(c)); }).view,
                 d))
    return d;
  return solve_table(c);
}

const ContactTableData& ContactTableCache::table(const ContactSpec& spec) {
  const std::string key = spec_key(spec);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = tables_.find(key);
  if (it != tables_.end()) return it->second;
  return tables_.emplace(key, build_contact_table(spec)).first->second;
}

std::size_t ContactTableCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tables_.size();
}

ContactTableData contact_table_for(const ContactSpec& spec, ContactTableCache* cache) {
  return cache ? cache->table(spec) : build_contact_table(spec);
}

std::shared_ptr<const WheelRailSide> build_elastic_contact(const ContactSpec& c) {
  if (c.type == "table") return solve_elastic(c);  // refused with its reason
  SharedBytes bytes =
      cached_geometry("elastic contact|" + elastic_key(c), profile_files(c), [&] { return solve_elastic(c)->to_bytes(); });
  if (auto side = WheelRailSide::from_bytes(std::move(bytes))) return side;
  return solve_elastic(c);
}

std::shared_ptr<const WheelRailSide> ContactTableCache::elastic(const ContactSpec& spec) {
  const std::string key = elastic_key(spec);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = elastic_.find(key);
  if (it != elastic_.end()) return it->second;
  return elastic_.emplace(key, build_elastic_contact(spec)).first->second;
}

std::shared_ptr<const WheelRailSide> elastic_contact_for(const ContactSpec& spec, ContactTableCache* cache) {
  return cache ? cache->elastic(spec) : build_elastic_contact(spec);
}

}  // namespace truckopt
