// safefs.h: opening files so that another process cannot redirect the open between a check and
// the use (issue 22). Folders are opened once as directory handles; a file is opened relative to
// such a handle, component by component, with symlinks refused on the way (openat2 with
// RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS when the kernel has it, else openat with O_NOFOLLOW per
// component), and checked with fstat after the open. Inputs are opened O_NONBLOCK, so a FIFO is
// refused after the open instead of blocking in it.
#pragma once
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace gk {

// An owned file descriptor (-1: none).
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(o.release()) {}
  Fd& operator=(Fd&& o) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd();
  int get() const { return fd_; }
  explicit operator bool() const { return fd_ >= 0; }
  int release() {
    int f = fd_;
    fd_ = -1;
    return f;
  }

 private:
  int fd_ = -1;
};

// A file's identity.
struct FileId {
  dev_t dev = 0;
  ino_t ino = 0;
  bool operator==(const FileId&) const = default;
};
inline FileId idOf(const struct stat& st) { return {st.st_dev, st.st_ino}; }

// True when the running kernel has openat2 (probed once; GMLRUN_NO_OPENAT2=1 in the environment
// says no, so that tests can run the fallback).
bool haveOpenat2();

// Opens `rel` (relative, no "..", no empty components) below the folder handle `dir` without
// following any symlink, with open(2) flags `flags` (O_CLOEXEC and O_NOFOLLOW are added). Returns
// -1 with errno set (ELOOP: a symlink on the way; EXDEV: it would leave the folder).
int openBeneath(int dir, const std::filesystem::path& rel, int flags);
// The fallback openBeneath uses without openat2: openat with O_NOFOLLOW, one component at a time.
int openBeneathByComponents(int dir, const std::filesystem::path& rel, int flags);

// An input file: opened, checked to be a regular file, its size; `dir` is its folder's handle
// (glTF buffers are opened below it), when the opener knows it.
struct InputFile {
  Fd fd;
  Fd dir;
  uint64_t size = 0;
};

// The reason an opened descriptor is not a regular file ("is a directory", "is a FIFO", ...),
// or "" when it is one. Fills *st.
std::string notRegular(int fd, struct stat* st);

// Opens `path` for reading anywhere (no sandbox: --unsafe, embedders) as an InputFile, with the
// folder's handle. Throws GeomError "cannot read 'PATH': WHY" for a missing file, a directory, a
// FIFO, a device.
InputFile openInput(const std::string& path);
// Checks an opened descriptor (fstat: a regular file), clears O_NONBLOCK and fills size. Throws
// GeomError "cannot read 'PATH': WHY" otherwise.
void checkInput(InputFile& in, const std::string& path);

// Reads the whole of an input into a string (at most `size` bytes, the size fstat gave).
bool readAll(int fd, char* buf, size_t size, size_t& got);

// ---- where outputs go

// The folder an output is created in (a handle) and the file's name there.
struct OutputPlace {
  Fd dir;
  std::string name;
};
// The place for `path` without a sandbox (its folder opened as it is).
OutputPlace outputPlaceOf(const std::string& path);

// Files no output may replace (the artefact), by identity, so a hard link or a rename does not
// get past it. Recorded when the artefact is opened at start-up.
void protectFileId(FileId id);
bool isProtectedFileId(FileId id);
void clearProtectedFileIds();

// The folder whose writers take a lock (the -o folder): its handle is flock()ed, exclusively, at
// the first write, and held until the process exits, so two runs into one folder do not mix their
// files (the second waits). Temporaries left in the folders written to by an earlier, killed run
// are removed then. Not set: no lock (embedders, unit tests).
void setLockedOutputFolder(int dirFd, const std::string& path);
// Called by every writer before it creates its temporary in `dir` (a folder handle).
void beforeCreatingIn(int dir);

// True when `name` has the form of this project's temporaries: ".NAME.tmp-PID-XXXXXXXXXXXX".
bool isTemporaryName(const std::string& name, long* pid = nullptr);

// The path made absolute, `.`/`..` removed and symlinks resolved as far as the path exists.
std::filesystem::path resolvePath(const std::filesystem::path& p);
// True when `p` (resolved) is `dir` or lies below it (both resolved).
bool pathUnder(const std::filesystem::path& p, const std::filesystem::path& dir);

}  // namespace gk
