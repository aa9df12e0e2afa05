// The reference pages of the input formats (docs/reference/*.md), generated from the
// tables the readers themselves walk, so that they cannot drift from what is read:
//   case         case_schema.hpp's keys and the vehicle parameter descriptors;
//   study, sweep, calibration   format_keys.hpp;
//   files        the file formats (profiles, contact tables, traces, track geometry): the
//                documentation at the head of each reader, from the source tree.
// `truckopt reference NAME` prints one; scripts/reference_pages.sh writes them all.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

const std::vector<std::string>& reference_page_names();
// The page as Markdown; throws std::invalid_argument for an unknown name, and
// std::runtime_error for `files` when the source tree is not where the binary was built.
std::string reference_page(const std::string& name);

}  // namespace truckopt
