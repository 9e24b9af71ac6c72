#include "tools/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "matches/match/log_file.h"

namespace mslsim::tools {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& option, const std::string& target,
                         const std::string& why) {
  throw InputError(option + " '" + target + "': " + why);
}

// Plain bytes through one descriptor, every write and the close checked.
void write_plain(const std::string& path, std::string_view text, int flags,
                 const std::string& option, const std::string& target) {
  const int fd = ::open(path.c_str(), flags | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0)
    refuse(option, target, std::string("cannot be written (") + std::strerror(errno) + ")");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      refuse(option, target, std::string("write failed (") + std::strerror(err) + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    refuse(option, target, std::string("write failed at close (") + std::strerror(errno) + ")");
}

void write_to(const std::string& path, std::string_view text, bool gzip, int flags,
              const std::string& option, const std::string& target) {
  if (!gzip) return write_plain(path, text, flags, option, target);
  try {
    LogLineWriter out(path, true);
    std::string_view body = text;
    if (!body.empty() && body.back() == '\n') body.remove_suffix(1);  // write_line adds it back
    out.write_line(body);
    out.close();
  } catch (const LogWriteError& e) {
    refuse(option, target, e.what());
  }
}

}  // namespace

void write_output_file(const std::string& target, std::string_view text, const std::string& option,
                       bool gzip) {
  if (target == "-") {
    std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
    check_standard_output(option + " '-'");
    return;
  }
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    if (fs::is_directory(fs::status(target, ec))) refuse(option, target, "is a directory");
    write_to(target, text, gzip, O_TRUNC, option, target);  // a device, a pipe, a link: in place
    return;
  }
  const std::string partial = target + ".partial";
  try {
    write_to(partial, text, gzip, O_CREAT | O_TRUNC, option, target);
  } catch (...) {
    fs::remove(partial, ec);
    throw;
  }
  fs::rename(partial, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    refuse(option, target, "cannot be written (" + ec.message() + ")");
  }
}

void check_standard_output(const std::string& what) {
  errno = 0;
  std::cout.flush();
  if (!std::cout) {
    const int err = errno;
    throw InputError(
        (what.empty() ? std::string() : what + ": ") + "standard output: write failed (" +
        (err != 0 ? std::string(std::strerror(err)) : std::string("the stream is in error")) + ")");
  }
}

}  // namespace mslsim::tools
