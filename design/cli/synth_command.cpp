#include "output/html_report.hpp"
#include "cli/failure.hpp"
#include "cli/synth_command.hpp"

#include <cstdint>
#include <cmath>
#include <iostream>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "channels.hpp"
#include "input/input_limits.hpp"
#include "input/case_reader.hpp"
#include "input/case_writer.hpp"
#include "output/run_directory.hpp"
#include "analysis/simulation.hpp"
#include "input/trace_io.hpp"

namespace truckopt {

int run_synth(const SynthArgs& a) {
  CurveEntryCase c;
  std::vector<const Channel*> chosen;
  std::uint32_t seed = 1;
  try {
    c = read_case_from_cli(a.file, a.overrides);
    if (a.channels.empty()) throw ConfigError("--channels: name at least one output channel");
    for (const std::string& name : a.channels) {
      const Channel* ch = find_channel(name);
      if (!ch) throw ConfigError("--channels: unknown channel '" + name + "'; known: " + channel_names());
      chosen.push_back(ch);
    }
    if (!(a.noise >= 0 && a.noise < 1)) throw ConfigError("--noise: expected a fraction in [0, 1)");
    if (!(a.every > 0)) throw ConfigError("--every: expected a positive number of seconds");
    if (!(c.simulation.duration / a.every <= kMaxOutputSamples))
      throw ConfigError(fmt::format("--every {:g}: {:.3g} samples of run.duration, more than the limit of {:.0f} "
                                    "(a fixed limit: lengthen --every)",
                                    a.every, c.simulation.duration / a.every, kMaxOutputSamples));
    seed = static_cast<std::uint32_t>(parse_whole_number("--seed", a.seed, 0, kMaxSeed));
  } catch (const ConfigError& e) {
    return report_failure(e);  // exit 2
  }
  try {
    const FreightCar car = c.make_car();
    Workspace ws = car.make_workspace();
    const SimulationResult r = simulate(car, c.initial ? *c.initial : car.centred_equilibrium(ws), c.simulation);
    ReferenceTrace t;
    for (double time = 0.0; time <= r.sim_time + 1e-12; time += a.every) t.abscissa.push_back(time);
    if (t.abscissa.size() < kMinimumTraceRows)
      throw ConfigError(fmt::format("--every: {} samples; at least {} needed", t.abscissa.size(), kMinimumTraceRows));
    std::mt19937_64 random(seed);
    nlohmann::json per = nlohmann::json::object();
    for (const Channel* ch : chosen) {
      std::vector<double> v;
      double ss = 0.0;
      for (double time : t.abscissa) {
        v.push_back(channel_at(r.samples, *ch, time));
        ss += v.back() * v.back();
      }
      const double rms = std::sqrt(ss / static_cast<double>(v.size()));
      const double sigma = a.noise * rms;
      std::normal_distribution<double> noise(0.0, 1.0);
      for (double& x : v) x += sigma * noise(random);
      t.channels.push_back(ch->name);
      t.values.push_back(v);
      t.sigma.push_back(sigma > 0 ? std::optional<double>(sigma) : std::nullopt);
      per[ch->name] = {{"rms", rms}, {"sigma", sigma}, {"unit", ch->unit}};
    }
    RunDirectory dir(a.out, "synth");
    dir.write("traces.csv", trace_csv(t, fmt::format("synthetic: {} with {:.3g} x RMS Gaussian noise, seed {}",
                                                     c.name, a.noise, seed)));
    dir.write("config.resolved.yaml", resolved_yaml(c, dir.path()));  // the truth
    nlohmann::json j;
    j["tool"] = tool_version();
    j["case"] = c.name;
    j["status"] = r.status == RunStatus::ok ? std::string("ok") : r.message;
    j["noise_fraction_of_rms"] = a.noise;
    j["seed"] = seed;
    j["every_s"] = a.every;
    j["samples"] = t.abscissa.size();
    j["channels"] = per;
    dir.write("synth.json", j.dump(2) + "\n");
    write_html_report(dir.path());
    std::cout << fmt::format("{}: {} channels x {} samples with {:.3g} x RMS noise; results in {}\n", c.name,
                             chosen.size(), t.abscissa.size(), a.noise, dir.path());
    return r.status == RunStatus::ok ? 0 : 1;
  } catch (const std::exception& e) {
    return report_command_failure(e);
  }
}

}  // namespace truckopt
