# Google Benchmark programs (opt-in: -DTRUCKOPT_BUILD_BENCH=ON). Report ratios measured in
# one run; absolute times drift on shared machines.
find_package(benchmark REQUIRED)
add_executable(truckopt_bench contact_table_bench.cpp)
target_link_libraries(truckopt_bench PRIVATE truckopt_model benchmark::benchmark_main)

add_executable(truckopt_stability_bench stability_bench.cpp)
target_link_libraries(truckopt_stability_bench PRIVATE truckopt_design benchmark::benchmark_main)

add_executable(truckopt_curve_entry_bench curve_entry_bench.cpp)
target_link_libraries(truckopt_curve_entry_bench PRIVATE truckopt_design benchmark::benchmark_main)

# Not a Google Benchmark: the integrator accuracy and speed-up tables of bench/README.md.
add_executable(truckopt_integrator_accuracy integrator_accuracy.cpp)
target_link_libraries(truckopt_integrator_accuracy PRIVATE truckopt_design)

# Not a Google Benchmark: the curving metrics from the integrator's steps against a fine
# output grid (issue 19's 0.1 %), with the time each takes.
add_executable(truckopt_metrics_accuracy metrics_accuracy.cpp)
target_link_libraries(truckopt_metrics_accuracy PRIVATE truckopt_design)

# Not a Google Benchmark: every elastic catalog car's step-observed curve entry on 2-6
# degree curves, its time, right-hand sides and metrics, for comparing two builds.
add_executable(truckopt_catalog_curve_entries catalog_curve_entries.cpp)
target_link_libraries(truckopt_catalog_curve_entries PRIVATE truckopt_design)
