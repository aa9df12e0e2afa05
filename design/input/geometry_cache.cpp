#include "input/geometry_cache.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "contact/byte_stream.hpp"

namespace truckopt {

namespace {

// An entry: this magic, the key, the payload and the payload's checksum, each a field of
// a ByteWriter, so that the payload's arrays lie aligned in the file.
constexpr std::string_view kMagic = "truckopt contact geometry 3\n";

// The folder is kept below this many bytes: every rebuilt executable keys new entries,
// and the old ones are never read again.
constexpr std::uintmax_t kFolderLimit = 256u << 20;

// FNV-1a, 64 bits, taken eight bytes at a time (a megabyte in a tenth of a millisecond,
// not one and a half): the entry's file name and its payload's checksum. The key itself
// is compared in full, so a collision costs a rebuild, never a wrong geometry.
std::uint64_t fnv1a(std::string_view s) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t h = 14695981039346656037ull;
  std::size_t i = 0;
  for (; i + 8 <= s.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, s.data() + i, 8);
    h = (h ^ word) * kPrime;
  }
  for (; i < s.size(); ++i) h = (h ^ static_cast<unsigned char>(s[i])) * kPrime;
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

// The file mapped read-only; read into memory where it cannot be mapped; empty when it
// cannot be read. Entries are never changed in place (written whole and renamed over), so
// a mapping stays as it was read while it is held. (An entry cut short by hand while a
// run holds it would end that run with SIGBUS, as any mapped file does.)
SharedBytes map_file(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  struct stat st {};
  void* at = MAP_FAILED;
  if (fstat(fd, &st) == 0 && st.st_size > 0)
    at = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
  close(fd);
  if (at == MAP_FAILED) {
    std::string bytes;
    return read_file(path, bytes) ? SharedBytes::copy_of(std::move(bytes)) : SharedBytes{};
  }
  const std::size_t size = static_cast<std::size_t>(st.st_size);
  return {std::string_view(static_cast<const char*>(at), size),
          std::shared_ptr<const void>(at, [size](void* p) { munmap(p, size); })};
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

void tidy_geometry_cache(const std::string& folder, std::uintmax_t limit) {
  namespace fs = std::filesystem;
  struct Entry {
    fs::path path;
    fs::file_time_type written;
    std::uintmax_t size;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    std::error_code stat_error;
    const auto written = fs::last_write_time(p, stat_error);
    if (stat_error) continue;
    if (p.extension() == ".tmp") {
      if (now - written > std::chrono::hours(1)) fs::remove(p, stat_error);
    } else if (p.extension() == ".bin") {
      const std::uintmax_t size = fs::file_size(p, stat_error);
      if (stat_error) continue;
      entries.push_back({p, written, size});
      total += size;
    }
  }
  if (total <= limit) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.written < b.written; });
  for (const Entry& e : entries) {
    if (total <= limit) break;
    std::error_code remove_error;
    if (fs::remove(e.path, remove_error)) total -= e.size;
  }
}

SharedBytes cached_geometry(const std::string& key, const std::vector<std::string>& files,
                            const std::function<std::string()>& build) {
  const std::string folder = geometry_cache_folder();
  if (folder.empty()) return SharedBytes::copy_of(build());
  std::string full = key + "\n" + executable_identity();
  for (const std::string& f : files) {
    std::string bytes;
    if (!read_file(f, bytes)) return SharedBytes::copy_of(build());  // the build reports the file's error
    full += fmt::format("\n{}:{:016x}:{}", f, fnv1a(bytes), bytes.size());
  }
  const std::string entry = fmt::format("{}/{:016x}.bin", folder, fnv1a(full));
  // The entry is mapped and its payload checked and used where it lies: a megabyte read
  // and copied twice (into a string, then into the geometry's arrays) took 3-5 ms of a
  // fresh process, the mapping a tenth of that.
  if (SharedBytes stored = map_file(entry); !stored.view.empty()) {
    ByteReader in(stored.view);
    std::string_view magic, stored_key, payload;
    std::uint64_t checksum = 0;
    if (in.get_view(magic) && magic == kMagic && in.get_view(stored_key) && stored_key == full &&
        in.get_view(payload) && in.get(checksum) && in.done() && checksum == fnv1a(payload))
      return {payload, std::move(stored.keeper)};
  }
  SharedBytes payload = SharedBytes::copy_of(build());
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  tidy_geometry_cache(folder, kFolderLimit);
  static std::atomic<unsigned> writes{0};  // threads of one process write apart too
  const std::string temporary = entry + fmt::format(".{}.{}.tmp", getpid(), writes++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return payload;  // nowhere to keep it: built every time
    ByteWriter body;
    body.put(kMagic);
    body.put(full);
    body.put(payload.view);
    body.put(fnv1a(payload.view));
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
