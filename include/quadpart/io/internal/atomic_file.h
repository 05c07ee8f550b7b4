//! \file io/internal/atomic_file.h
//! Output files are written to a temporary name in the same folder and renamed
//! once complete, so an interrupted run leaves no half-written file (doc/decisions.md).
#ifndef QUADPART_IO_INTERNAL_ATOMIC_FILE_H
#define QUADPART_IO_INTERNAL_ATOMIC_FILE_H

#include <quadpart/exceptions.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>

namespace quadpart {
namespace internal {

//! Calls `write(stream)` on a temporary file next to `path`, then renames it to
//! `path`. Throws `Error` naming the path when the file cannot be written.
inline void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                                  bool binary = false) {
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, binary ? std::ios::out | std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
    if (!out) throw Error("cannot write '" + path + "' (cannot create '" + tmp + "')");
    try {
      write(out);
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw Error("cannot write '" + path + "' (write error)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error("cannot write '" + path + "' (rename failed)");
  }
}

} // namespace internal
} // namespace quadpart

#endif
