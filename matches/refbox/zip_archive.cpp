#include "matches/refbox/zip_archive.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>

#include <unzip.h>
#include <zip.h>

#include "matches/config/config.h"

namespace mslsim::refbox {
namespace {

struct UnzCloser {
  void operator()(void* f) const { unzClose(f); }
};

std::string entry_error(const std::string& path, const std::string& entry,
                        const std::string& what) {
  return "zip file '" + path + "' entry '" + entry + "': " + what;
}

}  // namespace

std::vector<ZipEntry> read_zip(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError("zip file '" + path + "': no such file");
  std::unique_ptr<void, UnzCloser> zf(unzOpen64(path.c_str()));
  if (!zf) throw InputError("zip file '" + path + "': not a zip archive (or damaged)");
  std::vector<ZipEntry> out;
  for (int rc = unzGoToFirstFile(zf.get()); rc == UNZ_OK; rc = unzGoToNextFile(zf.get())) {
    unz_file_info64 info{};
    char name[1024] = {};
    if (unzGetCurrentFileInfo64(zf.get(), &info, name, sizeof name, nullptr, 0, nullptr, 0) !=
        UNZ_OK)
      throw InputError("zip file '" + path + "': a damaged directory entry");
    ZipEntry e;
    e.name = name;
    if (!e.name.empty() && e.name.back() == '/') continue;  // a folder
    if (info.uncompressed_size >
        static_cast<ZPOS64_T>(std::numeric_limits<std::ptrdiff_t>::max() / 2))
      throw InputError(entry_error(path, e.name, "too large to read"));
    if (unzOpenCurrentFile(zf.get()) != UNZ_OK)
      throw InputError(
          entry_error(path, e.name, "cannot be opened (encrypted or an unknown method)"));
    e.data.resize(static_cast<std::size_t>(info.uncompressed_size));
    std::size_t got = 0;
    while (got < e.data.size()) {
      const std::size_t want = std::min<std::size_t>(e.data.size() - got, 1U << 30);
      const int n = unzReadCurrentFile(zf.get(), e.data.data() + got, static_cast<unsigned>(want));
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    const int crc = unzCloseCurrentFile(zf.get());
    if (got != e.data.size() || crc != UNZ_OK)
      throw InputError(entry_error(path, e.name, "truncated or damaged (CRC)"));
    out.push_back(std::move(e));
  }
  return out;
}

void write_zip(const std::string& path, const std::vector<ZipEntry>& entries,
               long long modified_epoch_s) {
  const std::string tmp = path + ".part";
  zipFile zf = zipOpen64(tmp.c_str(), APPEND_STATUS_CREATE);
  if (!zf) throw InputError("zip file '" + path + "': cannot be written");
  zip_fileinfo info{};
  // The entries' date: the given moment (UTC), so that the same match gives the same bytes.
  const std::time_t when = static_cast<std::time_t>(modified_epoch_s);
  std::tm tm{};
  gmtime_r(&when, &tm);
  info.tmz_date = {static_cast<uInt>(tm.tm_sec),  static_cast<uInt>(tm.tm_min),
                   static_cast<uInt>(tm.tm_hour), static_cast<uInt>(tm.tm_mday),
                   static_cast<uInt>(tm.tm_mon),  static_cast<uInt>(tm.tm_year + 1900)};
  bool ok = true;
  for (const auto& e : entries) {
    ok = zipOpenNewFileInZip64(zf, e.name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr,
                               Z_DEFLATED, Z_DEFAULT_COMPRESSION,
                               e.data.size() >= 0xffffffffULL ? 1 : 0) == ZIP_OK;
    std::size_t done = 0;
    while (ok && done < e.data.size()) {
      const std::size_t n = std::min<std::size_t>(e.data.size() - done, 1U << 30);
      ok = zipWriteInFileInZip(zf, e.data.data() + done, static_cast<unsigned>(n)) == ZIP_OK;
      done += n;
    }
    ok = zipCloseFileInZip(zf) == ZIP_OK && ok;
    if (!ok) break;
  }
  ok = zipClose(zf, nullptr) == ZIP_OK && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError("zip file '" + path + "': cannot be written");
  }
}

}  // namespace mslsim::refbox
