// atomic_file.cpp: AtomicFile (atomic_file.h) and writeFileAtomic (mesh_io.h).
#include "atomic_file.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mesh_io_detail.h"
#include "tempfiles.h"

namespace gk {
namespace io {

AtomicFile::AtomicFile(const std::string& path, OutputPlace* given) : path_(path) {
  place_ = given ? std::move(*given) : outputPlaceOf(path);
  const std::string& name = place_.name;
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    failWrite(path, "not a file name");
  beforeCreatingIn(place_.dir.get());
  static const char* kAlnum = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  std::string stem = ".";  // appended, not "." + ...: GCC 12's -Wrestrict misreads that insert (PR 105329)
  stem.append(name, 0, 200).append(".tmp-").append(std::to_string(::getpid())).append("-");
  for (int attempt = 0;; ++attempt) {
    unsigned char r[12];
    if (::getrandom(r, sizeof r, 0) != ssize_t(sizeof r)) {
      static std::atomic<uint64_t> serial{0};
      uint64_t x = (uint64_t(::getpid()) << 32) ^ serial++ ^
                   uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
      for (auto& b : r)
        b = static_cast<unsigned char>(x >> 56), x = x * 6364136223846793005ull + 1442695040888963407ull;
    }
    tmp_ = stem;
    for (unsigned char b : r) tmp_ += kAlnum[b % 62];
    slot_ = registerTempFile(place_.dir.get(), tmp_.c_str());  // before it exists: a signal never leaves it behind
    const int fd = ::openat(place_.dir.get(), tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      f_ = ::fdopen(fd, "wb");
      if (!f_) {
        const int err = errno;
        ::close(fd);
        ::unlinkat(place_.dir.get(), tmp_.c_str(), 0);
        unregisterTempFile(slot_);
        failWrite(path, std::strerror(err));
      }
      return;
    }
    const int err = errno;
    unregisterTempFile(slot_);
    slot_ = -1;
    if (err != EEXIST || attempt >= 100) failWrite(path, std::strerror(err));
  }
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
  if (!committed_) ::unlinkat(place_.dir.get(), tmp_.c_str(), 0);
  unregisterTempFile(slot_);
}

void AtomicFile::commit() {
  const bool bad = std::fflush(f_) != 0 || std::ferror(f_) != 0;
  int err = errno;
  const bool closeBad = std::fclose(f_) != 0;
  if (closeBad && !bad) err = errno;
  f_ = nullptr;
  if (bad || closeBad) failWrite(path_, std::strerror(err));
  // The artefact is never replaced, under any of its names (a hard link to it, a rename).
  struct stat st;
  if (::fstatat(place_.dir.get(), place_.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && isProtectedFileId(idOf(st)))
    failWrite(path_, "it is the input artefact (or a link to it), which is never overwritten");
  if (::renameat(place_.dir.get(), tmp_.c_str(), place_.dir.get(), place_.name.c_str()) != 0)
    failWrite(path_, std::strerror(errno));
  committed_ = true;
}

}  // namespace io

using io::AtomicFile;

void writeFileAtomic(const std::string& path, std::string_view bytes, OutputPlace* place) {
  AtomicFile f(path, place);
  f.write(bytes);
  f.commit();
}

}  // namespace gk
