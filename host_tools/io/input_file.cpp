#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mdptrack::io {
namespace {

/// Closes a descriptor on every path out of the reader.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

/// Appends the file's bytes to *out, at most max_bytes + 1 of them (one more than allowed
/// tells an oversized file from one of exactly max_bytes).
template <typename Buffer>
bool ReadInto(const std::filesystem::path& path, size_t max_bytes, std::string_view what,
              Buffer* out, std::string* error) {
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) {
    *error = "cannot open " + std::string(what) + " " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) == 0 && S_ISDIR(st.st_mode)) {
    *error = std::string(what) + " " + path.string() + " is a folder, not a file";
    return false;
  }
  constexpr size_t kChunkBytes = size_t{1} << 16;
  out->clear();
  while (out->size() <= max_bytes) {
    const size_t old_size = out->size();
    const size_t want = std::min(kChunkBytes, max_bytes + 1 - old_size);
    out->resize(old_size + want);
    const ssize_t got = ::read(fd.get(), out->data() + old_size, want);
    if (got < 0) {
      if (errno == EINTR) {
        out->resize(old_size);
        continue;
      }
      *error =
          "cannot read " + std::string(what) + " " + path.string() + ": " + std::strerror(errno);
      return false;
    }
    out->resize(old_size + static_cast<size_t>(got));
    if (got == 0) return true;
  }
  *error = std::string(what) + " " + path.string() + " is larger than " +
           std::to_string(max_bytes) + " bytes, the most a " + std::string(what) + " can hold";
  return false;
}

}  // namespace

std::optional<std::vector<uint8_t>> ReadFileBounded(const std::filesystem::path& path,
                                                    size_t max_bytes, std::string_view what,
                                                    std::string* error) {
  std::vector<uint8_t> bytes;
  if (!ReadInto(path, max_bytes, what, &bytes, error)) return std::nullopt;
  return bytes;
}

std::optional<std::string> ReadTextFileBounded(const std::filesystem::path& path, size_t max_bytes,
                                               std::string_view what, std::string* error) {
  std::string text;
  if (!ReadInto(path, max_bytes, what, &text, error)) return std::nullopt;
  return text;
}

}  // namespace mdptrack::io
