// report.html: one self-contained page of a run folder, for a browser opened on the file
// system (no network, no scripts): the run's key numbers from summary.json, its tables
// (points.csv, front.csv), every figure embedded as a data: URI, the configuration, and
// links to the folder's other files. A study's folder gets its points as a table, which
// makes its page the study's index.
#pragma once

#include <string>

namespace truckopt {

// Writes <run_dir>/report.html (atomically). Returns false, saying why on stderr, when the
// folder has no summary.json (fit.json, synth.json) or cannot be written: a report is a
// convenience, the data files are the result.
bool write_html_report(const std::string& run_dir);
// Text made safe inside HTML (& < > ").
std::string html_escape(const std::string& s);

int run_report(const std::string& run_dir);

}  // namespace truckopt
