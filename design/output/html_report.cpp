#include "output/html_report.hpp"
#include "output/run_lock.hpp"
#include "output/run_directory.hpp"
#include "output/key_numbers.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace truckopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}


std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    for (int k = 3; k >= 0; --k) out += table[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = (unsigned char)bytes[i] << 16;
    if (i + 1 < bytes.size()) v |= (unsigned char)bytes[i + 1] << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string number(const json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_null()) return "—";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

bool scalar(const json& v) { return !v.is_object() && !v.is_array(); }

// Scalars of an object, nested objects flattened to "a.b" and short scalar arrays joined.
void flatten(const json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (scalar(v)) {
      out.push_back({key, number(v)});
    } else if (v.is_object()) {
      flatten(v, key, out);
    } else if (v.is_array() && v.size() <= 8 && std::all_of(v.begin(), v.end(), scalar)) {
      std::string s;
      for (const json& x : v) s += (s.empty() ? "" : ", ") + number(x);
      out.push_back({key, s});
    } else if (v.is_array() && !v.empty() && v.size() <= 8 &&
               std::all_of(v.begin(), v.end(), [](const json& x) {
                 return x.is_array() && x.size() <= 8 && std::all_of(x.begin(), x.end(), scalar);
               })) {  // intervals: [[from, to], ...]
      std::string s;
      for (const json& x : v) {
        std::string inner;
        for (const json& y : x) inner += (inner.empty() ? "" : ", ") + number(y);
        s += (s.empty() ? "[" : ", [") + inner + "]";
      }
      out.push_back({key, s});
    }
  }
}

// An array of objects as a table, one row each, columns their flattened scalars.
std::string object_table(const json& rows) {
  std::vector<std::string> columns;
  std::vector<std::vector<std::pair<std::string, std::string>>> flat;
  for (const json& r : rows) {
    flat.emplace_back();
    flatten(r, "", flat.back());
    for (const auto& [k, v] : flat.back())
      if (std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
  }
  std::string h = "<div class=scroll><table><tr>";
  for (const std::string& c : columns) h += "<th>" + html_escape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& row : flat) {
    h += "<tr>";
    for (const std::string& c : columns) {
      std::string cell;
      for (const auto& [k, v] : row)
        if (k == c) cell = v;
      h += "<td>" + html_escape(cell) + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</table></div>\n";
}

std::string csv_table(const std::string& csv, std::size_t max_rows) {
  std::istringstream in(csv);
  std::string line, h = "<div class=scroll><table>";
  std::size_t n = 0;
  while (std::getline(in, line) && n <= max_rows) {
    h += "<tr>";
    // Fields may be quoted (labels with commas).
    std::string field;
    bool quoted = false;
    auto cell = [&](bool head) { h += (head ? "<th>" : "<td>") + html_escape(field) + (head ? "</th>" : "</td>"); field.clear(); };
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cell(n == 0);
      else field += c;
    }
    cell(n == 0);
    h += "</tr>\n";
    ++n;
  }
  h += "</table></div>\n";
  if (std::getline(in, line)) h += fmt::format("<p class=note>First {} rows; the file has more.</p>\n", max_rows);
  return h;
}

const char* kStyle = R"(body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1100px;color:#222;padding:0 1em}
h1{font-size:1.5em}h2{font-size:1.15em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;font-size:.85em}td,th{border:1px solid #ddd;padding:.25em .5em;text-align:right;white-space:nowrap}
th{background:#f3f3f3}table.key th{white-space:normal;max-width:9em}table.key td{white-space:normal}td:first-child,th:first-child{text-align:left}.scroll{overflow-x:auto}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}figcaption{font-size:.85em;color:#555}
pre{background:#f7f7f7;padding:1em;overflow-x:auto;font-size:.8em}.note{color:#666;font-size:.85em}
.status-ok{color:#075}.status-bad{color:#a00})";

}  // namespace

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool write_html_report(const std::string& run_dir) {
  try {
    const fs::path dir(run_dir);
    // The folder is listed once, and the files looked for among its entries: each question
    // to the file system is a system call of about 25 us on a virtual machine.
    std::vector<fs::path> files;
    // Not the run's files: SQLite's write-ahead log and shared-memory index of an open
    // evaluations.db (its own, gone when the run closes the database), and the folder's
    // lock (run_lock.hpp) and marker (run_directory.hpp).
    const auto transient = [](const fs::path& f) {
      const std::string name = f.filename().string();
      const std::string tail = name.size() > 4 ? name.substr(name.size() - 4) : "";
      return name == kRunLockFile || name == kRunMarkerFile || tail == "-wal" || tail == "-shm";
    };
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && !transient(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    const auto listed = [&](const char* name) { return std::binary_search(files.begin(), files.end(), dir / name); };
    // The run's numbers: summary.json, or a calibration's fit.json, or synth.json.
    fs::path summary_path;
    for (const char* name : {"summary.json", "fit.json", "synth.json"})
      if (summary_path.empty() && listed(name)) summary_path = dir / name;
    if (summary_path.empty()) {
      std::cerr << "truckopt: " << run_dir << ": no summary.json (or fit.json, synth.json), no report\n";
      return false;
    }
    const json summary = json::parse(read_file(summary_path));
    std::string title = dir.filename().string();
    for (const char* k : {"case", "study", "name"})
      if (summary.contains(k) && summary[k].is_string()) title = summary[k].get<std::string>();

    std::string h = "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>" + html_escape(title) +
                    "</title><style>" + kStyle + "</style></head><body>\n<h1>" + html_escape(title) + "</h1>\n";
    if (summary.contains("status") && summary["status"].is_string()) {
      const std::string st = summary["status"].get<std::string>();
      h += fmt::format("<p>Status: <b class={}>{}</b></p>\n", st == "ok" ? "status-ok" : "status-bad", html_escape(st));
    }
    // What a designer judges first (key_numbers.hpp), then every number of the summary:
    // its scalars, then its arrays of objects as tables.
    const std::string key = key_numbers_html(summary);
    h += key;
    std::vector<std::pair<std::string, std::string>> flat;
    flatten(summary, "", flat);
    h += std::string("<h2>All numbers</h2>\n<details") + (key.empty() ? " open" : "") +
         "><summary>summary.json, every scalar (SI)</summary>\n<table>";
    for (const auto& [k, v] : flat)
      if (k != "status") h += "<tr><th>" + html_escape(k) + "</th><td>" + html_escape(v) + "</td></tr>\n";
    h += "</table>\n";
    for (const auto& [k, v] : summary.items())
      if (v.is_array() && !v.empty() && v[0].is_object()) h += "<h3>" + html_escape(k) + "</h3>\n" + object_table(v);
    h += "</details>\n";

    for (const char* table : {"compare.csv", "points.csv", "front.csv", "generations.csv"})
      if (listed(table))
        h += "<h2>" + std::string(table) + "</h2>\n" + csv_table(read_file(dir / table), 60);

    h += "<h2>Figures</h2>\n";
    int figures = 0;
    for (const fs::path& f : files) {
      const std::string ext = f.extension().string();
      if (ext != ".png" && ext != ".svg") continue;
      const std::string mime = ext == ".png" ? "image/png" : "image/svg+xml";
      h += "<figure><img alt=\"" + html_escape(f.filename().string()) + "\" src=\"data:" + mime + ";base64," +
           base64(read_file(f)) + "\"><figcaption>" + html_escape(f.filename().string()) + "</figcaption></figure>\n";
      ++figures;
    }
    if (figures == 0) h += "<p class=note>No figures in this folder (run without --no-figures, with gnuplot).</p>\n";

    h += "<h2>Configuration</h2>\n";
    int shown = 0;  // a sweep has one case per point: the first dozen are enough here
    for (const fs::path& f : files)
      if (f.extension() == ".yaml" && shown++ < 12)
        h += "<details" + std::string(shown == 1 ? " open" : "") + "><summary>" +
             html_escape(f.filename().string()) + "</summary><pre>" + html_escape(read_file(f)) + "</pre></details>\n";

    h += "<h2>Files</h2>\n<ul>\n";
    for (const fs::path& f : files)
      if (f.filename() != "report.html")
        h += "<li><a href=\"" + html_escape(f.filename().string()) + "\">" + html_escape(f.filename().string()) + "</a> (" +
             fmt::format("{:.1f} kB", fs::file_size(f) / 1024.0) + ")</li>\n";
    h += "</ul>\n</body></html>\n";

    PendingFile out((dir / "report.html").string());
    out.append(h);
    out.commit();
    return true;
  } catch (const std::exception& e) {
    std::cerr << "truckopt: report for " << run_dir << ": " << e.what() << "\n";
    return false;
  }
}

int run_report(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) {
    std::cerr << "truckopt: report: '" << run_dir << "' is not a run folder\n";
    return 2;
  }
  if (!write_html_report(run_dir)) return 2;
  std::cout << "  report in " << (fs::path(run_dir) / "report.html").string() << "\n";
  return 0;
}

}  // namespace truckopt
