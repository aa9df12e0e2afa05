// Phases 2 and 4 of the derivative: each wheelset's contact geometry and its wheel/rail
// forces (derivative_phases.hpp).
#include <cstring>

#include "derivative_phases.hpp"

namespace truckopt::phases {

int wheelset_roll(const ContactTable& table, const State& x, const double* rail_left,
                  const double* rail_right, Workspace& ws, double* roll, double* roll_rate) {
  using namespace layout;
  for (int i = 0; i < kWheelsetCount; ++i) {
    const int base = kWheelsetBase[i];
    const double y = x[base + kWsLateral];
    if (!table.evaluate(y - rail_left[i], y - rail_right[i], ws.geometry[i])) return i;
    roll[i] = ws.geometry[i].roll;
    roll_rate[i] = ws.geometry[i].roll_slope * x[base + kWsLateralRate];
  }
  return -1;
}

bool wheelset_contact(const ContactTable& table, const WheelRailParams& wheel_rail, int i,
                      const State& x, double rail_left, double rail_right,
                      const WheelsetMotion& motion, WheelsetLoads loads, Workspace& ws) {
  const int base = layout::kWheelsetBase[i];
  const double y = x[base + layout::kWsLateral];
  ContactGeometry& g = ws.geometry[i];
  if (!table.evaluate(y - rail_left, y - rail_right, g)) return false;
  WheelsetMotion m = motion;
  m.roll_rate = g.roll_slope * motion.lateral_rate;
  loads.roll_slope = g.roll_slope;
  loads.roll_accel_offset += g.roll_curvature * motion.lateral_rate * motion.lateral_rate;
  Workspace::ContactMemo& memo = ws.memo[static_cast<std::size_t>(i)];
  auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  if (!(memo.filled && same(memo.geometry, g) && same(memo.motion, m) && same(memo.loads, loads))) {
    const bool warm = ws.warm_start_contact && memo.filled;
    ws.contact[i] = solve_wheelset_contact(g, m, loads, wheel_rail, warm ? &ws.contact[i] : nullptr);
    memo = {true, g, m, loads};
  }
  ws.rail_left[i] = rail_left;
  ws.rail_right[i] = rail_right;
  return true;
}

}  // namespace truckopt::phases
