#include "input/irregularity_reader.hpp"
#include "quantity.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "input/case_source.hpp"
#include "input/config_error.hpp"
#include "input/track_geometry_io.hpp"
#include "track_perturbations.hpp"

namespace truckopt {
namespace {


// How long and how fine a source may be: a realisation beyond 100 km is a route no study
// runs; samples finer than 1 cm resolve nothing a wheel 0.84 m across feels.
constexpr Bound kStartBound = Bound::any.plausible(-1e5, 1e5);
constexpr Bound kLengthBound = Bound::positive.plausible(1.0, 1e5);
constexpr Bound kSpacingBound = Bound::positive.plausible(0.01, 1.0);
constexpr Bound kWavelengthBound = Bound::positive.plausible(0.5, 1000.0);
// Perturbation amplitudes up to the FRA class 1 limits (track_geometry_io.hpp): 5 in.
constexpr Bound kAmplitudeBound = Bound::any.plausible(-5 * kInch, 5 * kInch);

IrregularityChannel read_channel(Section& s, const char* key, const YAML::Node& n) {
  const std::string name = n.IsScalar() ? n.Scalar() : "";
  if (name == "alignment") return IrregularityChannel::alignment;
  if (name == "gauge") return IrregularityChannel::gauge;
  if (name != "cross_level") s.fail(key, n, "expected alignment, gauge or cross_level");
  return IrregularityChannel::cross_level;
}

}  // namespace

const std::vector<std::pair<const char*, std::vector<std::string>>>& irregularity_source_keys() {
  static const std::vector<std::pair<const char*, std::vector<std::string>>> k = {
      {"file", {"file", "lateral_positive", "cross_level_positive", "chord", "shortest", "longest"}},
      {"fra_class", {"fra_class", "seed", "start", "length", "spacing", "shortest", "longest", "channels", "fade"}},
      {"samples", {"samples"}},
      {"shape", {"shape", "channel", "rail", "amplitude", "wavelength", "count", "start"}},
  };
  return k;
}

namespace {

IrregularitySamples read_file(Section& s, const std::string& base_dir) {
  const std::string path = resolve_path(base_dir, s.text("file"));
  GeometryConventions c;
  c.lateral_positive_left = s.choice("lateral_positive", {"left", "right"}, "left") == "left";
  c.cross_level_positive_left_high = s.choice("cross_level_positive", {"left_high", "right_high"}, "left_high") == "left_high";
  IrregularitySamples out;
  try {
    out = read_track_geometry(path, c);
  } catch (const ConfigError& e) {  // the file's line, and the case's key that named it
    s.fail("file", s.raw("file"), e.what());
  }
  // A survey car's alignment as mid-chord offsets: converted to the space curve.
  if (s.has("chord")) {
    const double chord = s.quantity("chord", dim::length, Bound::positive.plausible(1.0, 100.0));
    const double half = 0.5 * chord / out.spacing;
    if (std::abs(half - std::round(half)) > 0.01)
      s.fail("chord", s.raw("chord"),
             fmt::format("half the chord must be a whole number of the file's {:.6g} m samples", out.spacing));
    if (out.alignment.empty()) s.fail("chord", s.raw("chord"), "the file has no alignment column to convert");
    const double shortest = s.quantity_or("shortest", dim::length, kWavelengthBound, 5 * kFoot);
    const double longest = s.quantity_or("longest", dim::length, kWavelengthBound, 1000 * kFoot);
    try {
      out.alignment = space_curve_from_mid_chord(out.alignment, out.spacing, chord, shortest, longest);
    } catch (const std::invalid_argument& e) {
      s.fail("chord", s.raw("chord"), e.what());
    }
  }
  return out;
}

IrregularitySamples read_fra(Section& s) {
  FraRealisation r;
  r.fra_class = s.whole_number_or<int>("fra_class", 1, 6, 4);
  r.seed = s.whole_number_or<std::uint64_t>("seed", 0, 1'000'000'000, 1);
  r.start = s.quantity_or("start", dim::length, kStartBound, 0.0);
  r.length = s.quantity("length", dim::length, kLengthBound);
  r.spacing = s.quantity_or("spacing", dim::length, kSpacingBound, 0.25);
  // FRA's fits hold for wavelengths of 5 to 1000 ft (the band of Hamid et al.'s survey
  // data, as open implementations of the spectra use it): the default band.
  r.shortest = s.quantity_or("shortest", dim::length, kWavelengthBound, 5 * kFoot);
  r.longest = s.quantity_or("longest", dim::length, kWavelengthBound, 1000 * kFoot);
  if (!(r.longest > r.shortest)) s.fail("longest", s.raw("longest"), "must be longer than shortest");
  if (r.shortest < 2.0 * r.spacing)
    s.fail("shortest", s.raw("shortest"), fmt::format("must be at least two samples ({:.4g} m)", 2.0 * r.spacing));
  // Faded over half the longest wavelength by default: a shorter fade bends the rails from
  // the design line to the realisation's long waves (tens of mm at 1000 ft in class 4)
  // within metres, a kink no real track has.
  r.fade = s.quantity_or("fade", dim::length, Bound::non_negative.plausible(0.0, 1e4), 0.5 * r.longest);
  if (!(2.0 * r.fade < r.length))
    s.fail(s.has("fade") ? "fade" : "length", s.raw(s.has("fade") ? "fade" : "length"),
           fmt::format("the realisation must be longer than its fade in and out ({:.4g} m each)", r.fade));
  if (s.has("channels")) {
    const YAML::Node list = s.raw("channels");
    if (!list.IsSequence() || list.size() == 0) s.fail("channels", list, "expected a list of alignment, gauge, cross_level");
    r.channels.clear();
    for (const YAML::Node& n : list) r.channels.push_back(read_channel(s, "channels", n));
  }
  return fra_samples(r);
}

IrregularitySamples read_perturbation(Section& s) {
  Perturbation p;
  p.shape = s.choice("shape", {"sine", "cusp"}, "") == "sine" ? PerturbationShape::sine : PerturbationShape::cusp;
  p.channel = read_channel(s, "channel", s.raw("channel"));
  const std::string rail = s.choice("rail", {"both", "left", "right"}, "both");
  p.rail = rail == "both" ? RailSide::both : rail == "left" ? RailSide::left : RailSide::right;
  p.amplitude = s.quantity("amplitude", dim::length, kAmplitudeBound);
  p.wavelength = s.quantity("wavelength", dim::length, kWavelengthBound);
  p.count = s.whole_number_or<int>("count", 1, 1000, 1);
  p.start = s.quantity_or("start", dim::length, kStartBound, 0.0);
  return perturbation_samples(p);
}

// Samples as the case writer gives them (SI, m): {start, spacing, alignment: [...], ...}.
IrregularitySamples read_samples(Section& parent) {
  Section s = parent.child("samples");
  s.expect({"start", "spacing", "alignment", "gauge", "cross_level"});
  IrregularitySamples out;
  out.start = s.quantity("start", dim::length, kStartBound);
  out.spacing = s.quantity("spacing", dim::length, kSpacingBound);
  auto channel = [&](const char* name, std::vector<double>& values) {
    if (!s.has(name)) return;
    const YAML::Node list = s.raw(name);
    if (!list.IsSequence()) s.fail(name, list, "expected a list of numbers (m)");
    for (const YAML::Node& v : list) {
      double x = NAN;
      try {
        x = v.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!std::isfinite(x) || std::abs(x) > 5 * kInch) s.fail(name, v, "expected a number of at most 5 in (m)");
      values.push_back(x);
    }
  };
  channel("alignment", out.alignment);
  channel("gauge", out.gauge);
  channel("cross_level", out.cross_level);
  s.finish();
  return out;
}

}  // namespace

std::shared_ptr<const TrackIrregularity> read_irregularities(const YAML::Node& list, const std::string& source,
                                                             const std::string& base_dir) {
  if (!list) return nullptr;
  if (!list.IsSequence() || list.size() == 0)
    throw ConfigError(where(source, list) + ": key 'track.irregularities': expected a list of sources (file, fra_class or shape)");
  std::vector<IrregularitySamples> sources;
  for (std::size_t k = 0; k < list.size(); ++k) {
    Section s(list[k], fmt::format("track.irregularities[{}]", k), source);
    const auto keys = [](const char* kind) {
      for (const auto& [k, list] : irregularity_source_keys())
        if (std::string(k) == kind) return list;
      throw std::logic_error("broken invariant: no irregularity source kind");
    };
    if (s.has("file")) {
      s.expect(keys("file"));
      sources.push_back(read_file(s, base_dir));
    } else if (s.has("fra_class")) {
      s.expect(keys("fra_class"));
      sources.push_back(read_fra(s));
    } else if (s.has("samples")) {
      s.expect(keys("samples"));
      sources.push_back(read_samples(s));
    } else if (s.has("shape")) {
      s.expect(keys("shape"));
      sources.push_back(read_perturbation(s));
    } else {
      throw ConfigError(where(source, list[k]) + ": key 'track.irregularities': each source has a file, a fra_class, a shape or samples");
    }
    s.finish();
  }
  IrregularitySamples all = combine_samples(sources);
  std::string why;
  if (!all.IsValid(&why)) throw ConfigError(where(source, list) + ": key 'track.irregularities': " + why);
  return std::make_shared<const TrackIrregularity>(std::move(all));
}

}  // namespace truckopt
