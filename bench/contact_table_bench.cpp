// Time to generate contact tables: the target is a 2 x 25 mm table at 0.05 mm
// (1001 rows) "well under a second".
#include <benchmark/benchmark.h>

#include <cmath>

#include "contact/profiles.hpp"
#include "contact/rigid_contact.hpp"

namespace {

using namespace truckopt;

// A flangeless circular tread on a circular rail head: contact exists over the whole
// +-25 mm, so the table has all 1001 rows.
struct TreadArc {
  double y0 = 0.75, r0 = 0.45, rho = 0.3;
  double root(double y) const { return std::sqrt(rho * rho - (y - y0) * (y - y0)); }
  double height(double y) const { return r0 - rho + root(y); }
  double slope(double y) const { return -(y - y0) / root(y); }
  double curvature(double y) const { return -rho * rho / std::pow(root(y), 3); }
  double y_min() const { return y0 - 0.07; }
  double y_max() const { return y0 + 0.07; }
};
struct RailArc {
  double yc = 0.755, rho = 0.3;
  double root(double y) const { return std::sqrt(rho * rho - (y - yc) * (y - yc)); }
  double height(double y) const { return -rho + root(y); }
  double slope(double y) const { return -(y - yc) / root(y); }
  double curvature(double y) const { return -rho * rho / std::pow(root(y), 3); }
  double y_min() const { return yc - 0.037; }
  double y_max() const { return yc + 0.037; }
};

void BM_Table_1001Rows_CircularTread(benchmark::State& state) {
  RigidContactOptions opt;
  opt.max_shift = 0.025;
  opt.step = 5e-5;
  opt.flange_top_margin = -1;
  std::size_t rows = 0;
  for (auto _ : state) {
    const RigidContactTable t = solve_rigid_contact(TreadArc{}, RailArc{}, opt);
    rows = t.data.y.size();
    benchmark::DoNotOptimize(t.data.roll.data());
  }
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_Table_1001Rows_CircularTread)->Unit(benchmark::kMillisecond);

void BM_Table_NewFreightWheel(benchmark::State& state) {
  NewRailShape rail;
  NewWheelShape wheel;
  wheel.tape_line_position = rail.gauge_face_position + 0.5 * rail.head_width -
                             rail.crown_radius * std::sin(std::atan(wheel.taper));
  wheel.flank_position = flank_position_for_clearance(wheel, rail, 0.375 * 0.0254, 0.625 * 0.0254);
  RigidContactOptions opt;
  opt.max_shift = 0.025;
  opt.step = 5e-5;
  std::size_t rows = 0;
  for (auto _ : state) {
    const RigidContactTable t = solve_rigid_contact(NewWheelProfile(wheel), NewRailProfile(rail), opt);
    rows = t.data.y.size();
    benchmark::DoNotOptimize(t.data.roll.data());
  }
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_Table_NewFreightWheel)->Unit(benchmark::kMillisecond);

}  // namespace
