#include "input/geometry_cache.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "contact/byte_stream.hpp"

namespace truckopt {

namespace {

constexpr const char* kMagic = "truckopt contact geometry 1\n";

// FNV-1a, 64 bits: the entry's file name and its payload's checksum (the key itself is
// compared in full, so a collision costs a rebuild, never a wrong geometry).
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string executable_identity() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return "unknown executable";
  const std::string exe(path, static_cast<std::size_t>(n));
  struct stat st {};
  if (stat(exe.c_str(), &st) != 0) return exe;
  return fmt::format("{}|{}|{}.{:09d}", exe, st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec);
}

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  if (size < 0) return false;
  out.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  return static_cast<bool>(in.read(out.data(), size));
}

// Temporary files a killed process left (a writer renames its own within milliseconds):
// those an hour old go.
void remove_stale_temporaries(const std::string& folder) {
  std::error_code ec;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::filesystem::path& p = it->path();
    if (p.extension() != ".tmp") continue;
    std::error_code stat_error;
    const auto written = std::filesystem::last_write_time(p, stat_error);
    if (!stat_error && now - written > std::chrono::hours(1)) std::filesystem::remove(p, stat_error);
  }
}

}  // namespace

std::string geometry_cache_folder() {
  if (const char* dir = std::getenv("TRUCKOPT_CACHE_DIR")) {
    const std::string d = dir;
    return d == "off" ? "" : d;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/truckopt";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/truckopt";
  return "";
}

std::string cached_geometry(const std::string& key, const std::vector<std::string>& files,
                            const std::function<std::string()>& build) {
  const std::string folder = geometry_cache_folder();
  if (folder.empty()) return build();
  std::string full = key + "\n" + executable_identity();
  for (const std::string& f : files) {
    std::string bytes;
    if (!read_file(f, bytes)) return build();  // the build reports the file's error
    full += fmt::format("\n{}:{:016x}:{}", f, fnv1a(bytes), bytes.size());
  }
  const std::string entry = fmt::format("{}/{:016x}.bin", folder, fnv1a(full));
  std::string stored;
  if (read_file(entry, stored) && stored.compare(0, std::strlen(kMagic), kMagic) == 0) {
    const std::string body = stored.substr(std::strlen(kMagic));
    ByteReader in(body);
    std::string stored_key, payload;
    std::uint64_t checksum = 0;
    if (in.get(stored_key) && stored_key == full && in.get(payload) && in.get(checksum) && in.done() &&
        checksum == fnv1a(payload))
      return payload;
  }
  const std::string payload = build();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  remove_stale_temporaries(folder);
  static std::atomic<unsigned> writes{0};  // threads of one process write apart too
  const std::string temporary = entry + fmt::format(".{}.{}.tmp", getpid(), writes++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return payload;  // nowhere to keep it: built every time
    ByteWriter body;
    body.put(full);
    body.put(payload);
    body.put(fnv1a(payload));
    out.write(kMagic, static_cast<std::streamsize>(std::strlen(kMagic)));
    out.write(body.bytes().data(), static_cast<std::streamsize>(body.bytes().size()));
    if (!out.flush()) {
      std::filesystem::remove(temporary, ec);
      return payload;
    }
  }
  std::filesystem::rename(temporary, entry, ec);
  if (ec) std::filesystem::remove(temporary, ec);
  return payload;
}

}  // namespace truckopt
