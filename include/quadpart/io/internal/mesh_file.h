//! \file io/internal/mesh_file.h
//! The bytes of a mesh file, mapped read-only into memory (one read of the file
//! when it cannot be mapped), and a cursor over them whose every refusal names the
//! file and the line (text) or the byte offset (binary) and what was expected.
#ifndef QUADPART_IO_INTERNAL_MESH_FILE_H
#define QUADPART_IO_INTERNAL_MESH_FILE_H

#include <quadpart/exceptions.h>
#include <quadpart/mesh/quad_topology.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace quadpart {
namespace internal {

//! A whole file in memory: `data()`..`data() + size()`. Throws `Invalid_input` naming
//! the path when the file is missing, a directory, unreadable or empty.
class Mesh_file {
public:
  explicit Mesh_file(const std::string& path) : path_(path) {
    // O_NONBLOCK: opening a FIFO without a writer must not hang (it reads as empty).
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
      const int err = errno;
      throw Invalid_input("cannot open '" + path + "': " +
                          (err == ENOENT ? std::string("no such file or not readable") : std::strerror(err)));
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
      ::close(fd);
      throw Invalid_input("cannot open '" + path + "': it is a directory, not a mesh file");
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    if (S_ISREG(st.st_mode) && st.st_size > 0) {
      size_ = static_cast<std::size_t>(st.st_size);
      void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
      if (m != MAP_FAILED) {
        map_ = static_cast<const char*>(m);
        ::madvise(m, size_, MADV_SEQUENTIAL);
        ::close(fd);
        return;
      }
    }
    // Not mappable (a pipe, a special file): one sequential read.
    size_ = 0;
    char chunk[1 << 16];
    for (;;) {
      ssize_t n = ::read(fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        const int err = errno;
        ::close(fd);
        throw Invalid_input("cannot read '" + path + "': " + std::strerror(err));
      }
      if (n == 0) break;
      copy_.insert(copy_.end(), chunk, chunk + n);
    }
    ::close(fd);
    size_ = copy_.size();
    if (size_ == 0) throw Invalid_input("'" + path + "' is empty");
  }
  Mesh_file(const Mesh_file&) = delete;
  Mesh_file& operator=(const Mesh_file&) = delete;
  ~Mesh_file() {
    if (map_) ::munmap(const_cast<char*>(map_), size_);
  }
  const char* data() const { return map_ ? map_ : copy_.data(); }
  std::size_t size() const { return size_; }
  const std::string& path() const { return path_; }

private:
  std::string path_;
  const char* map_ = nullptr;
  std::size_t size_ = 0;
  std::vector<char> copy_;
};

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

//! A position in a text (or the text part of a binary) file.
class Text_cursor {
public:
  //! `trim_tail`: trailing NUL bytes and blanks end the text (editors and exporters
  //! that pad files with them are common; other mesh readers accept them).
  Text_cursor(const Mesh_file& f, bool trim_tail)
      : path_(f.path()), begin_(f.data()), end_(f.data() + f.size()), p_(f.data()) {
    if (trim_tail)
      while (end_ > begin_ && (end_[-1] == '\0' || is_space(end_[-1]))) --end_;
  }

  const char* pos() const { return p_; }
  void set_pos(const char* p) { p_ = p; }
  const char* begin() const { return begin_; }
  const char* end() const { return end_; }
  bool at_end() const { return p_ >= end_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  const std::string& path() const { return path_; }

  //! 1-based line of `at` (counted only when an error is reported).
  std::size_t line_of(const char* at) const {
    return 1 + static_cast<std::size_t>(std::count(begin_, std::min(at, end_), '\n'));
  }
  [[noreturn]] void fail_at(const char* at, const std::string& what) const {
    throw Invalid_input("'" + path_ + "' line " + std::to_string(line_of(at)) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(p_, what); }
  [[noreturn]] void fail_byte(std::size_t offset, const std::string& what) const {
    throw Invalid_input("'" + path_ + "' byte " + std::to_string(offset) + ": " + what);
  }

  //! What stands at `at`, for messages: the token, "end of file", "end of line" or a byte code.
  std::string found(const char* at) const {
    if (at >= end_) return "the end of the file";
    if (*at == '\n' || *at == '\r') return "the end of the line";
    const unsigned char c = static_cast<unsigned char>(*at);
    if (c < 32 || c >= 127) {
      static const char* hex = "0123456789abcdef";
      return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
    }
    const char* e = at;
    while (e < end_ && e - at < 40 && !is_space(*e) && *e != '\0') ++e;
    return "'" + std::string(at, e) + "'";
  }

  void skip_blanks() {
    while (p_ < end_ && is_blank(*p_)) ++p_;
  }
  //! Blanks, newlines and (when `comments`) '#' comments up to the end of their line.
  void skip_space(bool comments) {
    for (;;) {
      while (p_ < end_ && is_space(*p_)) ++p_;
      if (comments && p_ < end_ && *p_ == '#') {
        skip_line();
        continue;
      }
      return;
    }
  }
  //! Past the next '\n' (or to the end).
  void skip_line() {
    const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
    p_ = nl ? static_cast<const char*>(nl) + 1 : end_;
  }
  bool at_eol() const { return p_ >= end_ || *p_ == '\n' || *p_ == '\r'; }
  //! A token may end at a blank, a newline, a comment or the end.
  bool token_ends(const char* q) const { return q >= end_ || is_space(*q) || *q == '#'; }

  //! The next run of non-space bytes (without skipping anything first).
  std::string word() {
    const char* s = p_;
    while (p_ < end_ && !is_space(*p_) && *p_ != '\0') ++p_;
    return std::string(s, p_);
  }

  //! A decimal number (sign, digits, point, exponent; also nan/inf, which are read and
  //! refused by the caller, so that the message names the vertex). Correctly rounded.
  template <class Real>
  bool try_real(Real& x) {
    const char* s = p_;
    if (s < end_ && *s == '+') ++s;
    auto r = std::from_chars(s, end_, x, std::chars_format::general);
    if (r.ec == std::errc::result_out_of_range) {
      // Denormal underflow or overflow: strtod's answer (0 or +-inf, the same as CGAL's sscanf).
      std::string tok(s, r.ptr);
      x = static_cast<Real>(std::strtod(tok.c_str(), nullptr));
    } else if (r.ec != std::errc()) {
      return false;
    }
    if (!token_ends(r.ptr)) return false;
    p_ = r.ptr;
    return true;
  }
  template <class Real>
  Real real(const char* what) {
    Real x{};
    if (!try_real(x)) fail("expected " + std::string(what) + ", found " + found(p_));
    return x;
  }

  //! A decimal integer (optional sign), whole token.
  bool try_integer(long long& v) {
    const char* s = p_;
    if (s < end_ && *s == '+') ++s;
    auto r = std::from_chars(s, end_, v);
    if (r.ec != std::errc()) return false;
    if (!token_ends(r.ptr) && *r.ptr != '/') return false;
    p_ = r.ptr;
    return true;
  }
  long long integer(const char* what) {
    long long v = 0;
    const char* at = p_;
    if (!try_integer(v)) {
      // A number that does not fit is named as such, not as "not a number".
      const char* s = at + (at < end_ && (*at == '+' || *at == '-'));
      if (s < end_ && *s >= '0' && *s <= '9') fail("expected " + std::string(what) + ", found " + found(at) + " (too large)");
      fail("expected " + std::string(what) + ", found " + found(at));
    }
    return v;
  }

private:
  std::string path_;
  const char* begin_;
  const char* end_;
  const char* p_;
};

//! A declared count checked against what the rest of the file can hold, before anything is
//! allocated for it: each item takes at least `min_bytes` bytes.
inline void check_count_fits(const Text_cursor& c, const char* at, long long count, const char* what,
                             const char* plural, std::size_t min_bytes, std::size_t available) {
  if (count < 0) c.fail_at(at, "negative " + std::string(what) + " count " + std::to_string(count));
  if (count > static_cast<long long>(std::numeric_limits<index_t>::max()))
    c.fail_at(at, std::string(what) + " count " + std::to_string(count) + " exceeds the largest supported (" +
                      std::to_string(std::numeric_limits<index_t>::max()) + ")");
  if (static_cast<unsigned long long>(count) > available / std::max<std::size_t>(min_bytes, 1) + 1)
    c.fail_at(at, "declares " + std::to_string(count) + " " + plural + ", but the " + std::to_string(available) +
                      " bytes left in the file can hold at most " +
                      std::to_string(available / std::max<std::size_t>(min_bytes, 1) + 1));
}

//! The refusal of a face of degree != 4 when only quads are asked for.
inline std::string non_quad_message(std::size_t face, long long degree) {
  return "face " + std::to_string(face) + " has " + std::to_string(degree) +
         " vertices, not 4 (quadpart partitions pure quad meshes; `--set refine=linear` "
         "refines polygons into quads)";
}

} // namespace internal
} // namespace quadpart

#endif
