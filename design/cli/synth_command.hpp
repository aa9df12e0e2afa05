// truckopt synth: reference traces made by the model itself, with known parameters and
// seeded measurement noise, so that calibration can be tested against a known answer.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct SynthArgs {
  std::string file;                    // case YAML; empty: the embedded baseline
  std::vector<std::string> overrides;  // key=value on the case
  std::vector<std::string> channels;   // output channels (objectives/channels.hpp)
  double noise = 0.02;                 // Gaussian, standard deviation as a fraction of each channel's RMS
  std::string seed = "1";  // as typed: a whole number from 0 to 2^32 - 1, checked by run_synth
  double every = 0.01;                 // s between samples
  std::string out;
};

// Writes traces.csv (with the sigma row) and synth.json; the case's resolved
// configuration is the truth. Exit code 0, 1 when the run stopped early, 2 bad input.
int run_synth(const SynthArgs& args);

}  // namespace truckopt
