// A log file read or written line by line, plain text or gzip (docs/design.md §5c: a log whose name
// ends in .gz is gzip, and every reader of logs reads both). zlib does the compression; the reader
// tells gzip from plain text by the file's first bytes, so a renamed file still reads.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "matches/config/config.h"

namespace mslsim {

// A file that could not be written (created, written, flushed or closed): names it and the
// system's reason ("No space left on device"). An InputError: exit 2 (docs/robustness.md).
class LogWriteError : public InputError {
 public:
  using InputError::InputError;
};

// True when `path` names a gzip file (it ends in ".gz"): the writer compresses those.
bool is_gzip_path(std::string_view path);

// The whole of a file, plain or gzip (told apart as LogLineReader does): results and team files
// read the same way as logs. Nothing when it cannot be opened; corrupt gzip data: InputError.
std::optional<std::string> read_whole_file(const std::string& path);

class LogLineReader {
 public:
  // Opens `path`; InputError naming it when it cannot be read.
  explicit LogLineReader(const std::string& path);
  ~LogLineReader();
  LogLineReader(const LogLineReader&) = delete;
  LogLineReader& operator=(const LogLineReader&) = delete;

  // The next line without its '\n' (a last line without one too); false at the end of the file.
  // Truncated or corrupt gzip data: InputError naming the file and the line it broke in.
  bool next(std::string& line);
  std::size_t line_number() const { return line_number_; }  // of the line last returned, from 1
  bool last_line_had_newline() const { return had_newline_; }
  bool compressed() const { return compressed_; }
  const std::string& path() const { return path_; }
  // "log file 'PATH' line N": the start of every message about the line last returned.
  std::string where() const;

 private:
  bool fill();  // reads more of the file into buffer_; false at its end
  std::string path_;
  void* file_ = nullptr;  // gzFile (zlib's, which reads plain files as they are)
  bool compressed_ = false;
  std::string buffer_;
  std::size_t start_ = 0;  // first unread byte of buffer_
  bool at_end_ = false;
  std::size_t line_number_ = 0;
  bool had_newline_ = true;
};

class LogLineWriter {
 public:
  // Creates or truncates `path`, gzip when is_gzip_path(path); LogWriteError when it cannot.
  explicit LogLineWriter(const std::string& path);
  // The same, gzip as `gzip` says (a temporary file whose name does not end in .gz).
  LogLineWriter(const std::string& path, bool gzip);
  ~LogLineWriter();  // closes (errors are then lost: call close() to see them)
  LogLineWriter(const LogLineWriter&) = delete;
  LogLineWriter& operator=(const LogLineWriter&) = delete;

  // Writes `line` and a '\n'; LogWriteError when the write fails.
  void write_line(std::string_view line);
  // Makes everything written so far readable (a complete gzip block): a reader of a log still
  // being written, or of one whose writer was killed afterwards, sees every line up to here.
  void flush();
  // Finishes the file (the gzip trailer); LogWriteError when that fails. Idempotent.
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* file_ = nullptr;  // gzFile, or FILE* for a plain file
  bool compressed_ = false;
};

}  // namespace mslsim
