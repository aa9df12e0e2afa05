// The baseline's linear critical speed: the target is "well under 100 ms".
#include <benchmark/benchmark.h>

#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "critical_speed.hpp"

namespace {

using namespace truckopt;

void BM_LinearCriticalSpeed_Baseline(benchmark::State& state) {
  const CurveEntryCase c = read_case(parse_yaml(catalog_yaml("baseline"), "baseline"), "baseline");
  const ContactTable table(c.contact_table);
  CriticalSpeedOptions o;  // 5-60 m/s, 12 speeds scanned, bisection to 0.05 m/s
  double v = 0;
  for (auto _ : state) {
    v = critical_speed(c.vehicle, table, o).speed;
    benchmark::DoNotOptimize(v);
  }
  state.counters["speed_mps"] = v;
}
BENCHMARK(BM_LinearCriticalSpeed_Baseline)->Unit(benchmark::kMillisecond);

void BM_StateMatrixAndEigenvalues(benchmark::State& state) {
  const CurveEntryCase c = read_case(parse_yaml(catalog_yaml("baseline"), "baseline"), "baseline");
  const ContactTable table(c.contact_table);
  for (auto _ : state) {
    const FreightCar car = linearised_car(c.vehicle, table, 30.0, LinearisationOptions{});
    benchmark::DoNotOptimize(modes(car, state_matrix(car)).size());
  }
}
BENCHMARK(BM_StateMatrixAndEigenvalues)->Unit(benchmark::kMillisecond);

}  // namespace
