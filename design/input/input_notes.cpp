#include "input/input_notes.hpp"

#include <algorithm>
#include <mutex>

namespace truckopt {
namespace {

std::mutex notes_mutex;
std::vector<std::string>& notes() {
  static std::vector<std::string> n;
  return n;
}

}  // namespace

void add_input_note(const std::string& note) {
  if (note.empty()) return;
  const std::lock_guard<std::mutex> lock(notes_mutex);
  if (std::find(notes().begin(), notes().end(), note) == notes().end()) notes().push_back(note);
}

std::vector<std::string> take_input_notes() {
  const std::lock_guard<std::mutex> lock(notes_mutex);
  std::vector<std::string> out;
  out.swap(notes());
  return out;
}

}  // namespace truckopt
