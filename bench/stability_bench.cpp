// The linear critical speed as the optimiser asks it (issue 19: about a millisecond or
// two), and its parts: the state matrix, the eigenvalues alone, the modes with shapes.
#include <benchmark/benchmark.h>

#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "critical_speed.hpp"

namespace {

using namespace truckopt;

CurveEntryCase catalog_case(const char* name) {
  return read_case(parse_yaml(catalog_yaml(name), name), name);
}

// The catalog car's critical speed with its own stability settings (5-60 m/s, 12 speeds).
void critical_speed_of(benchmark::State& state, const char* name) {
  const CurveEntryCase c = catalog_case(name);
  const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
  const VehicleParams p = with_table_creep(c.vehicle, table, c.elastic_contact.get());
  double v = 0;
  for (auto _ : state) {
    v = critical_speed(p, table, c.stability).speed;
    benchmark::DoNotOptimize(v);
  }
  state.counters["speed_mps"] = v;
}
void BM_LinearCriticalSpeed_Baseline(benchmark::State& state) { critical_speed_of(state, "baseline"); }
void BM_LinearCriticalSpeed_Radial(benchmark::State& state) { critical_speed_of(state, "radial"); }
BENCHMARK(BM_LinearCriticalSpeed_Baseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LinearCriticalSpeed_Radial)->Unit(benchmark::kMillisecond);

void BM_StateMatrix(benchmark::State& state) {
  const CurveEntryCase c = catalog_case("baseline");
  const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
  for (auto _ : state) {
    const FreightCar car = linearised_car(c.vehicle, table, 30.0, LinearisationOptions{});
    benchmark::DoNotOptimize(state_matrix(car).A.data());
  }
}
BENCHMARK(BM_StateMatrix)->Unit(benchmark::kMillisecond);

void BM_Eigenvalues(benchmark::State& state) {
  const CurveEntryCase c = catalog_case("baseline");
  const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
  const StateMatrix m = state_matrix(linearised_car(c.vehicle, table, 30.0, LinearisationOptions{}));
  for (auto _ : state) benchmark::DoNotOptimize(least_stable_real_part(m.A));
  state.counters["states"] = static_cast<double>(m.states.size());
}
BENCHMARK(BM_Eigenvalues)->Unit(benchmark::kMillisecond);

void BM_StateMatrixAndModes(benchmark::State& state) {
  const CurveEntryCase c = catalog_case("baseline");
  const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
  for (auto _ : state) {
    const FreightCar car = linearised_car(c.vehicle, table, 30.0, LinearisationOptions{});
    benchmark::DoNotOptimize(modes(car, state_matrix(car)).size());
  }
}
BENCHMARK(BM_StateMatrixAndModes)->Unit(benchmark::kMillisecond);

}  // namespace
