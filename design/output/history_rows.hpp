// The rows of a run's two time histories, one sample at a time: for the files written
// after a run (report.cpp) and as it goes (history_stream.cpp).
#pragma once

#include <cstddef>

#include "analysis/observation.hpp"
#include "output/csv_text.hpp"

namespace truckopt {

// timeseries.csv: its header, room for `samples` rows.
CsvText timeseries_text(std::size_t samples);
// One row a sample: time, distance and every channel (objectives/channels.hpp).
void add_timeseries_row(const Observation& o, CsvText& csv);

// patches.csv: its header, room for `rows` rows.
CsvText patches_text(std::size_t rows);
// The rows of loaded patches (normal force above zero).
std::size_t patches_rows_of(const Observation& o);
void add_patches_rows(const Observation& o, CsvText& csv);

}  // namespace truckopt
