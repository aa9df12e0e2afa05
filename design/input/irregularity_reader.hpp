// track.irregularities in a case: a list of sources whose channels add, each one of
//
//   - {file: survey.csv, lateral_positive: left, cross_level_positive: left_high}
//       measured geometry (track_geometry_io.hpp), its path relative to the case file;
//       with `chord: 62 ft` its alignment column is a survey car's mid-chord offsets on
//       that chord (49 CFR 213.55), converted to the space curve over `shortest` to
//       `longest` (5 to 1000 ft; model/track_spectra.hpp, space_curve_from_mid_chord);
//   - {fra_class: 4, seed: 1, start: 0 m, length: 1 km, shortest: 5 ft, longest: 1000 ft,
//      spacing: 0.25 m, channels: [alignment, cross_level], fade: 500 ft}
//       a realisation of the FRA class's spectra (model/track_spectra.hpp; gauge only when
//       listed in `channels`, its level being in doubt: model/README.md), each channel
//       its own stream of the seed, faded in and out (raised cosine) over `fade` (by
//       default half the longest wavelength) so that the car meets it from the design
//       geometry. The car starts centred on the design line: start the irregularities
//       ahead of it;
//   - {shape: sine | cusp, channel: alignment | gauge | cross_level, rail: both | left |
//      right, amplitude: 0.75 in, wavelength: 39 ft, count: 10, start: 100 ft}
//       deterministic perturbations: `count` whole wavelengths of a sine (amplitude A:
//       A sin(2 pi u / wavelength)) or of cusps (A (1 - |sin(pi u / wavelength)|) - A: a dip
//       of depth A at every joint, u = 0, wavelength, ...; the shape of low joints on
//       jointed rail, 39 ft their usual spacing). `rail` moves one rail only: its lateral
//       position (alignment: half the alignment and the gauge's widening) or, for
//       cross-level, its height (left raises the cross-level, right lowers it).
//
//   - {samples: {start: 0, spacing: 0.25, alignment: [...], gauge: [...], cross_level: [...]}}
//       the samples themselves, in m: what a run's resolved case.yaml holds.
//
// All are sampled on one even grid (the finest source's spacing) over the sources' union;
// outside its own range a source adds nothing.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "input/yaml_section.hpp"
#include "track_irregularity.hpp"

namespace truckopt {

// The irregularities of track.irregularities (a YAML sequence), or nullptr when absent.
std::shared_ptr<const TrackIrregularity> read_irregularities(const YAML::Node& list, const std::string& source,
                                                             const std::string& base_dir);

// The keys of each kind of source (named by the key that makes it: file, fra_class, samples,
// shape): what the reader accepts, and the reference page lists.
const std::vector<std::pair<const char*, std::vector<std::string>>>& irregularity_source_keys();

}  // namespace truckopt
