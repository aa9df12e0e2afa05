// Writes the Hertz table (contact/hertz_table.hpp) as a C++ source file, its numbers as
// hexadecimal floating-point literals, so that the program holds the very doubles this
// computation gives. Run by the build: truckopt_hertz_table OUTPUT.cpp
#include <cmath>
#include <cstdio>
#include <string>

#include "contact/hertz_table.hpp"

namespace {

bool write_array(std::FILE* out, const std::array<truckopt::HertzEllipse, truckopt::HertzNodes::kCount>& a) {
  std::fputs("{{\n", out);
  for (const truckopt::HertzEllipse& e : a) {
    if (!std::isfinite(e.k) || !std::isfinite(e.f1) || !std::isfinite(e.f2)) return false;
    std::fprintf(out, "    {%a, %a, %a},\n", e.k, e.f1, e.f2);
  }
  std::fputs("}}", out);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: truckopt_hertz_table OUTPUT.cpp\n");
    return 2;
  }
  const std::string path = argv[1], partial = path + ".part";
  std::FILE* out = std::fopen(partial.c_str(), "w");
  if (!out) {
    std::perror(partial.c_str());
    return 1;
  }
  const truckopt::HertzNodes nodes = truckopt::compute_hertz_nodes();
  std::fputs("// Written by truckopt_hertz_table (model/contact/hertz_table_main.cpp) when the program is\n"
             "// built: do not edit.\n"
             "#include \"contact/hertz_table.hpp\"\n\n"
             "namespace truckopt {\n\n"
             "const HertzNodes kHertzNodes = {\n",
             out);
  bool ok = write_array(out, nodes.value);
  std::fputs(",\n", out);
  ok = ok && write_array(out, nodes.slope);
  std::fputs("};\n\n}  // namespace truckopt\n", out);
  ok = std::fclose(out) == 0 && ok;
  if (!ok || std::rename(partial.c_str(), path.c_str()) != 0) {
    std::fprintf(stderr, "truckopt_hertz_table: %s not written\n", path.c_str());
    std::remove(partial.c_str());
    return 1;
  }
  return 0;
}
