// The native part of the Python module `truckopt` (python/truckopt/__init__.py wraps it):
// cases, curve entries, critical speeds and a study's curving problem, by the same code
// as the CLI. Large arrays are handed to numpy without a copy; long calls release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "channels.hpp"
#include "analysis/stability.hpp"
#include "critical_speed.hpp"
#include "curving.hpp"
#include "curving_problem.hpp"
#include "input/case_reader.hpp"
#include "input/case_source.hpp"
#include "input/case_writer.hpp"
#include "input/catalog.hpp"
#include "input/config_error.hpp"
#include "input/study.hpp"
#include "input/yaml_document.hpp"
#include "output/report.hpp"

namespace py = pybind11;
using namespace truckopt;

namespace {

// A case document with its overrides, read afresh on each use (so a set key is checked as
// the CLI checks it).
struct PyCase {
  YAML::Node root;
  std::string source, directory;
  std::vector<std::string> sets;  // key=value, as the CLI's --set (they name the run)
  CurveEntryCase read() const {
    CurveEntryCase c = read_case_in(YAML::Clone(root), source, directory);
    c.name = name_with_overrides(c.name, sets);
    return c;
  }
};

PyCase load_case(const std::string& name_or_path) {
  const CaseDocument d = name_or_path.empty() ? CaseDocument{parse_yaml(catalog_yaml("baseline"), "baseline"), "baseline"}
                                              : load_case_document(name_or_path);
  return {d.root, d.source, case_directory(d.source), {}};
}

// A case from YAML text (a dict in the YAML's structure, dumped as JSON by the wrapper).
PyCase case_from_text(const std::string& text, const std::string& directory) {
  return {parse_yaml(text, "<dict>"), "<dict>", directory, {}};
}

void set_key(PyCase& c, const std::string& key, const std::string& value) {
  apply_override(c.root, key + "=" + value, c.source);
  anchor_override_paths(c.root, key, "");
  c.sets.push_back(key + "=" + value);
}

// The time histories as one array (samples x columns) owned by numpy, with their names.
py::tuple histories(const SimulationResult& r) {
  std::vector<std::string> names{"time_s", "distance_m"};
  for (const Channel& ch : channels()) names.push_back(ch.column());
  const std::size_t rows = r.samples.size(), cols = names.size();
  auto* data = new std::vector<double>(rows * cols);
  for (std::size_t i = 0; i < rows; ++i) {
    double* row = data->data() + i * cols;
    row[0] = r.samples[i].time;
    row[1] = r.samples[i].distance;
    std::size_t k = 2;
    for (const Channel& ch : channels()) row[k++] = ch.value(r.samples[i]);
  }
  py::capsule owner(data, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  py::array_t<double> a({rows, cols}, {cols * sizeof(double), sizeof(double)}, data->data(), owner);
  return py::make_tuple(a, names);
}

py::tuple py_simulate(const PyCase& pc) {
  CurveEntryCase c = pc.read();
  std::string summary;
  SimulationResult result;
  {
    py::gil_scoped_release free;
    const FreightCar car = c.make_car();
    if (!c.initial) {
      Workspace ws = car.make_workspace();
      c.initial = car.centred_equilibrium(ws);
    }
    CurvingRun run = run_curving(car, *c.initial, c.simulation);
    summary = summary_json(c, run.simulation, run.curving);
    result = std::move(run.simulation);
  }
  py::tuple h = histories(result);
  return py::make_tuple(summary, h[0], h[1]);
}

py::dict py_stability(const PyCase& pc) {
  const CurveEntryCase c = pc.read();
  CriticalSpeed v;
  {
    py::gil_scoped_release free;
    const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
    v = critical_speed(c.vehicle, table, c.stability);
  }
  py::dict d;
  d["speed_m_s"] = v.speed;
  d["status"] = v.status == CriticalSpeed::Status::found ? "found"
                : v.status == CriticalSpeed::Status::stable_in_range ? "stable in range"
                                                                     : "unstable at lowest speed";
  d["frequency_Hz"] = v.frequency;
  d["mode"] = v.mode;
  return d;
}

// The linear modes at each of `speeds` (m/s) on tangent track, least stable first, as
// `truckopt stability` writes them to eigen.csv: the root loci.
py::list py_modes(const PyCase& pc, const std::vector<double>& speeds) {
  CurveEntryCase c = pc.read();
  LinearCriticalSpeed l;
  {
    py::gil_scoped_release free;
    const ContactTable table(c.contact_table, c.contact.flange_contact_angle);
    c.vehicle = with_table_creep(c.vehicle, table, c.elastic_contact.get());
    l = linear_critical_speed(c.vehicle, table, c.stability.linearisation, speeds, 1e-3, /*scan_modes=*/true);
  }
  py::list out;
  for (const auto& sample : l.scan) {
    py::list modes;
    for (const Mode& m : sample.modes) {
      py::dict d;
      d["real_per_s"] = m.eigenvalue.real();
      d["imag_per_s"] = m.eigenvalue.imag();
      d["frequency_Hz"] = m.frequency;
      d["damping_ratio"] = m.damping_ratio;
      d["description"] = m.description;
      modes.append(d);
    }
    py::dict s;
    s["speed_m_s"] = sample.speed;
    s["modes"] = modes;
    out.append(s);
  }
  return out;
}

// The case's contact table (built from its profiles, or read from its table file) as
// arrays by column name.
py::dict py_contact(const PyCase& pc) {
  const CurveEntryCase c = pc.read();
  const ContactTableData& t = c.contact_table;
  py::dict d;
  const auto column = [](const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); };
  d["y_m"] = column(t.y);
  d["r_left_m"] = column(t.r_left);
  d["r_right_m"] = column(t.r_right);
  d["delta_left_rad"] = column(t.delta_left);
  d["delta_right_rad"] = column(t.delta_right);
  d["roll_rad"] = column(t.roll);
  d["source"] = t.source;
  return d;
}

// A study's curving problem over the unit box, as the study's solver sees it.
struct PyProblem {
  Study study;
  std::unique_ptr<CurvingProblem> problem;
};

std::shared_ptr<PyProblem> open_problem(const std::string& path, const std::vector<std::string>& overrides,
                                        int threads) {
  auto p = std::make_shared<PyProblem>();
  p->study = read_study(path, overrides, study_kind(path));
  if (threads > 0) p->study.setup->threads = threads;  // designs of a batch at once
  py::gil_scoped_release free;
  p->problem = make_curving_problem(p->study.setup, p->study.constrained);
  return p;
}

}  // namespace

PYBIND11_MODULE(_truckopt, m) {
  m.doc() = "truckopt's native core (use the truckopt package)";
  static py::exception<ConfigError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      // The CLI's one line, and the key it names as the exception's second argument.
      PyErr_SetObject(input_error.ptr(), py::make_tuple(e.what(), e.key()).ptr());
    }
  });
  py::class_<PyCase>(m, "_Case")
      .def("set", &set_key)
      .def("resolved", [](const PyCase& c) { return resolved_yaml(c.read()); })
      .def_property_readonly("name", [](const PyCase& c) { return c.read().name; });
  m.def("_load_case", &load_case);
  m.def("_case_from_text", &case_from_text);
  m.def("_simulate", &py_simulate);
  m.def("_stability", &py_stability);
  m.def("_contact", &py_contact);
  m.def("_modes", &py_modes);
  py::class_<PyProblem, std::shared_ptr<PyProblem>>(m, "_Problem")
      .def("fitness",
           [](const PyProblem& p, const std::vector<double>& x) {
             py::gil_scoped_release free;
             return p.problem->fitness(x);
           })
      .def("batch_fitness",
           [](const PyProblem& p, const std::vector<std::vector<double>>& xs) {
             std::vector<std::vector<double>> out;
             {
               py::gil_scoped_release free;
               for (const Evaluation& e : p.problem->batch_fitness(xs)) out.push_back(e.fitness);
             }
             return out;
           })
      .def_property_readonly("threads", [](const PyProblem& p) { return p.study.setup->threads; })
      .def_property_readonly("bounds", [](const PyProblem& p) { return p.problem->get_bounds(); })
      .def_property_readonly("variables",
                             [](const PyProblem& p) {
                               std::vector<std::string> n;
                               for (const DesignVariable& v : p.study.setup->space.variables()) n.push_back(v.name);
                               return n;
                             })
      .def("values", [](const PyProblem& p, const std::vector<double>& x) { return p.study.setup->space.values(x); })
      .def("to_unit", [](const PyProblem& p, const std::vector<double>& values) {
        std::vector<double> u;
        for (std::size_t i = 0; i < values.size(); ++i) u.push_back(p.study.setup->space.variables()[i].to_unit(values[i]));
        return u;
      });
  m.def("_open_problem", &open_problem, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
        py::arg("threads") = 0);
}
