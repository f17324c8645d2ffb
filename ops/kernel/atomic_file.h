// atomic_file.h: the one way the kernel writes a file (writeFileAtomic, mesh_io.h, is its API):
// a temporary beside the target, renamed into place on commit. Internal to the kernel.
#pragma once
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "mesh_io_detail.h"
#include "safefs.h"

namespace gk::io {

// A temporary file next to the target; commit() renames it into place, otherwise it is removed.
// The temporary is created in the target's folder handle with O_CREAT | O_EXCL | O_NOFOLLOW under a
// random name, so nothing planted there (a symlink out, a hard link to the artefact) is written
// through, and the rename is relative to the same handle, so the folder cannot be swapped midway.
class AtomicFile {
 public:
  AtomicFile(const std::string& path, OutputPlace* given);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();
  void write(const void* p, size_t n) {
    if (n && std::fwrite(p, 1, n, f_) != n) failWrite(path_, std::strerror(errno));
  }
  void write(std::string_view s) { write(s.data(), s.size()); }
  void commit();

 private:
  std::string path_, tmp_;
  OutputPlace place_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
  int slot_ = -1;  // in the registry of temporary files that SIGINT/SIGTERM remove
};

}  // namespace gk::io
