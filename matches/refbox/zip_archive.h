// A zip archive read and written through zlib's minizip (Debian libminizip-dev): the container
// of a RefBox match log (docs/refbox.md). Entries are held whole in memory.
#pragma once

#include <string>
#include <vector>

namespace mslsim::refbox {

struct ZipEntry {
  std::string name;  // the path inside the archive
  std::string data;  // its bytes, uncompressed
};

// Every file entry of the archive at `path`, in archive order (folders left out).
// InputError naming the file (and the entry) when it is missing, not a zip or damaged.
std::vector<ZipEntry> read_zip(const std::string& path);

// Writes `entries` deflated to a temporary beside `path` and renames it over `path`, so that
// nothing half-written is ever left under the final name. InputError naming the file.
void write_zip(const std::string& path, const std::vector<ZipEntry>& entries,
               long long modified_epoch_s = 0);

}  // namespace mslsim::refbox
