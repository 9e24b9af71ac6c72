#include "matches/match/log_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <zlib.h>

#include "matches/config/config.h"

namespace mslsim {
namespace {

constexpr unsigned kChunk = 1u << 16;      // bytes read or buffered per zlib call
constexpr const char* kWriteMode = "wb6";  // gzip level 6, zlib's default trade of size for time
constexpr const char* kPlainWriteMode = "wbT";  // zlib's transparent mode: no compression

gzFile gz(void* f) { return static_cast<gzFile>(f); }

// zlib's message for the file's last error; Z_OK when there is none.
int gz_error(void* f, std::string& message) {
  int code = Z_OK;
  const char* text = gzerror(gz(f), &code);
  message = text ? text : "";
  return code;
}

// What went wrong in the last write: the system's reason when zlib says Z_ERRNO (a full disk).
std::string write_reason(void* f, int saved_errno) {
  std::string message;
  const int code = f ? gz_error(f, message) : Z_ERRNO;
  if ((code == Z_ERRNO || message.empty()) && saved_errno != 0) return std::strerror(saved_errno);
  return message.empty() ? "zlib error " + std::to_string(code) : message;
}

}  // namespace

bool is_gzip_path(std::string_view path) {
  return path.size() > 3 && path.substr(path.size() - 3) == ".gz";
}

LogLineReader::LogLineReader(const std::string& path) : path_(path) {
  file_ = gzopen(path.c_str(), "rb");
  if (!file_) throw InputError("log file '" + path + "': cannot be read");
  gzbuffer(gz(file_), kChunk);
  compressed_ = gzdirect(gz(file_)) == 0;
}

LogLineReader::~LogLineReader() {
  if (file_) gzclose_r(gz(file_));
}

std::string LogLineReader::where() const {
  return "log file '" + path_ + "' line " + std::to_string(line_number_);
}

bool LogLineReader::fill() {
  if (at_end_) return false;
  buffer_.erase(0, start_);
  start_ = 0;
  const std::size_t old = buffer_.size();
  buffer_.resize(old + kChunk);
  const int n = gzread(gz(file_), buffer_.data() + old, kChunk);
  std::string message;
  const int code = gz_error(file_, message);
  // zlib hands out what it could decompress before an error and reports the error with it; the
  // lines before the break are whole, so the error is raised when nothing more comes.
  if (n < 0 || (n == 0 && code != Z_OK)) {
    const std::string what = code == Z_ERRNO ? "cannot be read" : "truncated or corrupt gzip data";
    throw InputError("log file '" + path_ + "' line " + std::to_string(line_number_ + 1) + ": " +
                     what + " (zlib: " + message + ")");
  }
  buffer_.resize(old + static_cast<std::size_t>(n));
  if (n == 0) at_end_ = true;
  return n > 0;
}

bool LogLineReader::next(std::string& line) {
  std::size_t searched = start_;
  for (;;) {
    const std::size_t nl = buffer_.find('\n', searched);
    if (nl != std::string::npos) {
      line.assign(buffer_, start_, nl - start_);
      start_ = nl + 1;
      ++line_number_;
      had_newline_ = true;
      return true;
    }
    searched = buffer_.size() - start_;  // offset after the compaction fill() does
    if (!fill()) break;
  }
  if (start_ >= buffer_.size()) return false;
  line.assign(buffer_, start_, std::string::npos);
  start_ = buffer_.size();
  ++line_number_;
  had_newline_ = false;
  return true;
}

std::optional<std::string> read_whole_file(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return std::nullopt;
  std::string text, chunk(kChunk, '\0');
  for (;;) {
    const int n = gzread(f, chunk.data(), kChunk);
    std::string message;
    const int code = gz_error(f, message);
    if (n < 0 ||
        (n == 0 && code != Z_OK)) {  // a cut gzip stream ends with an error, not at its end
      gzclose_r(f);
      throw InputError("file '" + path + "': truncated or corrupt gzip data (zlib: " + message +
                       ")");
    }
    if (n == 0) break;
    text.append(chunk, 0, static_cast<std::size_t>(n));
  }
  gzclose_r(f);
  return text;
}

LogLineWriter::LogLineWriter(const std::string& path) : LogLineWriter(path, is_gzip_path(path)) {}

LogLineWriter::LogLineWriter(const std::string& path, bool gzip) : path_(path), compressed_(gzip) {
  file_ = gzopen(path.c_str(), compressed_ ? kWriteMode : kPlainWriteMode);
  if (!file_)
    throw LogWriteError("log file '" + path + "': cannot be written (" + std::strerror(errno) +
                        ")");
  gzbuffer(gz(file_), kChunk);
}

LogLineWriter::~LogLineWriter() {
  try {
    close();
  } catch (const std::exception&) {  // a destructor must not throw; close() reports it to callers
  }
}

void LogLineWriter::write_line(std::string_view line) {
  if (!file_) throw std::logic_error("log '" + path_ + "' written after it was closed");
  const bool ok =
      (line.empty() || gzwrite(gz(file_), line.data(), static_cast<unsigned>(line.size())) > 0) &&
      gzputc(gz(file_), '\n') == '\n';
  if (!ok)
    throw LogWriteError("log file '" + path_ + "': write failed (" + write_reason(file_, errno) +
                        ")");
}

void LogLineWriter::flush() {
  if (file_ && gzflush(gz(file_), Z_SYNC_FLUSH) != Z_OK)
    throw LogWriteError("log file '" + path_ + "': flush failed (" + write_reason(file_, errno) +
                        ")");
}

void LogLineWriter::close() {
  if (!file_) return;
  errno = 0;
  const int rc = gzclose_w(gz(file_));
  const int saved = errno;
  file_ = nullptr;
  if (rc != Z_OK)
    throw LogWriteError("log file '" + path_ + "': closing failed (" +
                        (rc == Z_ERRNO && saved != 0 ? std::string(std::strerror(saved))
                                                     : "zlib error " + std::to_string(rc)) +
                        ")");
}

}  // namespace mslsim
