// Contact geometry built from profiles, kept on disk between processes: the rigid table
// and the elastic contact's resampled profiles and minima take 50-100 ms to build and are
// the same for every run of a case, so a second `truckopt simulate` reads them instead.
//
// Where: $TRUCKOPT_CACHE_DIR, else $XDG_CACHE_HOME/truckopt, else $HOME/.cache/truckopt;
// TRUCKOPT_CACHE_DIR=off (or an empty value, or no writable place) builds every time.
// Safety: an entry's key holds everything the geometry depends on (the contact spec's
// numbers to 17 digits, the bytes of every profile file it reads) and the identity of this
// very executable (its path, size and modification time), since bytes of one build need not
// suit another; the whole key is stored in the entry and compared, and a checksum guards
// the payload. An entry that does not match is rebuilt and replaced; entries are written to
// a temporary file and renamed, so a reader never sees half of one.
// Tidiness: each writer removes temporary files a killed writer left once they are an hour
// old, and keeps the folder below 256 MB (every rebuilt executable keys new entries, the
// old ones are never read again), the oldest written first.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "contact/byte_stream.hpp"

namespace truckopt {

// The folder entries go in, "" when caching is off.
std::string geometry_cache_folder();

// The bytes `build` makes for `key`: from the cache when an entry for the key is intact
// (where they lie in the mapped entry, which the result keeps), else built, stored (when
// the folder can be written) and returned. `files`: the files
// the geometry is read from, whose contents join the key.
// What a writer does before it writes: temporary files an hour old go, then entries
// (*.bin), oldest written first, until the folder holds at most `limit` bytes of them.
void tidy_geometry_cache(const std::string& folder, std::uintmax_t limit);

SharedBytes cached_geometry(const std::string& key, const std::vector<std::string>& files,
                            const std::function<std::string()>& build);

}  // namespace truckopt
