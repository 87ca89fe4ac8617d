#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <system_error>

namespace mdptrack::io {
namespace {

namespace fs = std::filesystem;

fs::path FolderOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

/// The permission bits a new file gets from open(2) under the current umask; the bits of the
/// file being replaced when there is one.
mode_t ModeFor(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

bool SamePath(const fs::path& a, const fs::path& b) {
  std::error_code ec_a;
  std::error_code ec_b;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec_a), ec_a);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec_b), ec_b);
  if (!ec_a && !ec_b && ca == cb) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

bool CheckDistinctOutputs(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs, std::string* error) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    for (const NamedPath& in : inputs) {
      if (!in.path.empty() && SamePath(out.path, in.path)) {
        *error = out.option + " " + out.path.string() + " is the same file as " + in.option + " " +
                 in.path.string();
        return false;
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (SamePath(out.path, outputs[j].path)) {
        *error = out.option + " " + out.path.string() + " is the same file as " +
                 outputs[j].option + " " + outputs[j].path.string();
        return false;
      }
    }
  }
  return true;
}

bool CheckWritableFile(const fs::path& path, std::string* error) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    *error = "cannot write " + path.string() + ": it is a folder";
    return false;
  }
  const fs::path folder = FolderOf(path);
  if (!fs::is_directory(folder, ec)) {
    *error = "cannot write " + path.string() + ": folder " + folder.string() + " does not exist";
    return false;
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    *error = "cannot write " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0) {
    *error = "cannot write " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool PrepareOutputFolder(const fs::path& dir, std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) {
    *error = "cannot create folder " + dir.string() + (ec ? ": " + ec.message() : std::string());
    return false;
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    *error = "cannot write into folder " + dir.string() + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool WriteFileAtomically(const fs::path& path, const std::function<bool(std::ostream&)>& produce,
                         std::string* error) {
  const mode_t mode = ModeFor(path);
  std::string tmp = (FolderOf(path) / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    *error = "cannot open " + path.string() + " for writing: " + std::strerror(errno);
    return false;
  }
  const bool mode_ok = ::fchmod(fd, mode) == 0;
  ::close(fd);
  bool ok = mode_ok;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    ok = ok && static_cast<bool>(out) && produce(out);
    out.flush();
    ok = ok && static_cast<bool>(out);
    out.close();
    ok = ok && static_cast<bool>(out);
  }
  if (!ok) {
    std::remove(tmp.c_str());
    *error = "write to " + path.string() + " failed";
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    *error = "cannot write " + path.string() + ": " + why;
    return false;
  }
  return true;
}

bool WriteFileAtomically(const fs::path& path, std::string_view bytes, std::string* error) {
  return WriteFileAtomically(
      path,
      [bytes](std::ostream& out) {
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return static_cast<bool>(out);
      },
      error);
}

bool FlushStandardOutput(const char* tool) {
  std::cout.flush();
  const bool cout_ok = static_cast<bool>(std::cout);
  const bool stdout_ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  if (cout_ok && stdout_ok) return true;
  std::fprintf(stderr, "%s: cannot write to standard output: output lost\n", tool);
  return false;
}

}  // namespace mdptrack::io
