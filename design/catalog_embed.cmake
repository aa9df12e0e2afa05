# Writes a C++ source holding every catalog YAML file as a raw string literal.
# Inputs: CATALOG_DIR, OUTPUT.
file(GLOB files "${CATALOG_DIR}/*.yaml")
list(SORT files)
set(body "")
foreach(f IN LISTS files)
  get_filename_component(stem "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "    {\"${stem}\", R\"TRUCKOPT_YAML(${text})TRUCKOPT_YAML\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from design/catalog/*.yaml by catalog_embed.cmake. Do not edit.
#include \"input/catalog.hpp\"
#include <stdexcept>
namespace truckopt {
const std::vector<CatalogEntry>& catalog() {
  static const std::vector<CatalogEntry> entries = {
${body}  };
  return entries;
}
const char* catalog_yaml(const std::string& name) {
  for (const CatalogEntry& e : catalog())
    if (name == e.name) return e.yaml;
  throw std::out_of_range(\"no catalog entry '\" + name + \"'\");
}
const char* catalog_directory() { return \"${CATALOG_DIR}\"; }
}  // namespace truckopt
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
