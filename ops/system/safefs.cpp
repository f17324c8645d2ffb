// safefs.cpp: folder handles, opens that follow no symlink, identity checks, the output lock and
// the removal of stale temporaries (see safefs.h).
#include "safefs.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/syscall.h>
#include <unistd.h>
#ifdef __has_include
#if __has_include(<linux/openat2.h>)
#include <linux/openat2.h>
#define GK_HAVE_OPENAT2_H 1
#endif
#endif

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "geom.h"

namespace gk {

namespace fs = std::filesystem;

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.release();
  }
  return *this;
}
Fd::~Fd() {
  if (fd_ >= 0) ::close(fd_);
}

namespace {

#if defined(GK_HAVE_OPENAT2_H) && defined(SYS_openat2)
long rawOpenat2(int dir, const char* path, int flags, uint64_t resolve) {
  struct open_how how {};
  how.flags = uint64_t(flags);
  how.mode = 0;
  how.resolve = resolve;
  return ::syscall(SYS_openat2, dir, path, &how, sizeof how);
}
constexpr uint64_t kBeneath = RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS | RESOLVE_NO_MAGICLINKS;
#endif

}  // namespace

bool haveOpenat2() {
#if defined(GK_HAVE_OPENAT2_H) && defined(SYS_openat2)
  // A container's seccomp filter may answer ENOSYS or EPERM: then the fallback is used.
  static const bool have = [] {
    if (const char* no = std::getenv("GMLRUN_NO_OPENAT2"); no && *no && *no != '0') return false;
    const long fd = rawOpenat2(AT_FDCWD, "/", O_PATH | O_DIRECTORY | O_CLOEXEC, kBeneath & ~uint64_t(RESOLVE_BENEATH));
    if (fd < 0) return false;
    ::close(int(fd));
    return true;
  }();
  return have;
#else
  return false;
#endif
}

// A path below a folder, with no "..", root or empty component (errno EXDEV), and not empty
// (ENOENT): what the two openers accept.
static bool isPlainRelative(const fs::path& rel) {
  for (const auto& c : rel)
    if (c == ".." || c == "/" || c.empty()) {
      errno = EXDEV;
      return false;
    }
  if (rel.empty()) {
    errno = ENOENT;
    return false;
  }
  return true;
}

int openBeneath(int dir, const fs::path& rel, int flags) {
  flags |= O_CLOEXEC | O_NOFOLLOW;
  if (!isPlainRelative(rel)) return -1;
#if defined(GK_HAVE_OPENAT2_H) && defined(SYS_openat2)
  if (haveOpenat2()) return int(rawOpenat2(dir, rel.c_str(), flags, kBeneath));
#endif
  return openBeneathByComponents(dir, rel, flags);
}

int openBeneathByComponents(int dir, const fs::path& rel, int flags) {
  flags |= O_CLOEXEC | O_NOFOLLOW;
  if (!isPlainRelative(rel)) return -1;
  // One component at a time, none of them a symlink.
  Fd cur;
  int at = dir;
  auto it = rel.begin();
  for (auto next = std::next(it); next != rel.end(); it = next, ++next) {
    if (*it == ".") continue;
    const int f = ::openat(at, it->c_str(), O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (f < 0) {
      if (errno == ENOTDIR) {  // O_PATH|O_NOFOLLOW opens a symlink itself: say so
        struct stat st;
        if (::fstatat(at, it->c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode)) errno = ELOOP;
      }
      return -1;
    }
    cur = Fd(f);
    at = f;
  }
  return ::openat(at, it->c_str(), flags);
}

std::string notRegular(int fd, struct stat* st) {
  if (::fstat(fd, st) != 0) return std::strerror(errno);
  if (S_ISREG(st->st_mode)) return "";
  if (S_ISDIR(st->st_mode)) return "is a directory";
  if (S_ISFIFO(st->st_mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(st->st_mode)) return "is a socket, not a regular file";
  if (S_ISCHR(st->st_mode) || S_ISBLK(st->st_mode)) return "is a device, not a regular file";
  return "not a regular file";
}

void checkInput(InputFile& in, const std::string& path) {
  struct stat st;
  const std::string why = notRegular(in.fd.get(), &st);
  if (!why.empty()) throw GeomError("cannot read '" + path + "': " + why);
  const int fl = ::fcntl(in.fd.get(), F_GETFL);
  if (fl >= 0 && (fl & O_NONBLOCK)) ::fcntl(in.fd.get(), F_SETFL, fl & ~O_NONBLOCK);
  in.size = uint64_t(st.st_size);
}

InputFile openInput(const std::string& path) {
  InputFile in;
  const fs::path p(path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw GeomError("cannot read '" + path +
                    "': " + (err == ENOENT ? std::string("no such file") : std::strerror(err)));
  }
  in.fd = Fd(fd);
  checkInput(in, path);
  const std::string parent = p.parent_path().string();
  in.dir = Fd(::open(parent.empty() ? "." : parent.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
  return in;
}

bool readAll(int fd, char* buf, size_t size, size_t& got) {
  got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, buf + got, std::min<size_t>(size - got, size_t(1) << 30));
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) break;
    got += size_t(n);
  }
  return true;
}

OutputPlace outputPlaceOf(const std::string& path) {
  const fs::path p(path);
  OutputPlace o;
  o.name = p.filename().string();
  const std::string parent = p.parent_path().string();
  const int fd = ::open(parent.empty() ? "." : parent.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw GeomError("cannot write '" + path + "': " + std::strerror(errno));
  o.dir = Fd(fd);
  return o;
}

// ---------------------------------------------------------------- protected files, lock, stale temporaries

namespace {

std::mutex gMu;
std::vector<FileId> gProtected;
int gLockDir = -1;  // the -o folder's handle (not owned: the sandbox keeps it open)
std::string gLockPath;
bool gLocked = false;
std::vector<FileId> gSwept;  // folders whose stale temporaries were removed

bool pidAlive(long pid) { return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM); }

void sweep(int dir, bool locked) {
  const int fd = ::openat(dir, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  DIR* d = ::fdopendir(fd);
  if (!d) {
    ::close(fd);
    return;
  }
  const long self = long(::getpid());
  while (const dirent* e = ::readdir(d)) {
    long pid = 0;
    if (!isTemporaryName(e->d_name, &pid) || pid == self) continue;
    struct stat st;
    if (::fstatat(dir, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid())
      continue;
    // Under the lock no other run writes here, so every temporary is stale; elsewhere only one
    // whose process is gone (a reused PID keeps its file: a leftover, never a live one removed).
    if (locked || !pidAlive(pid)) ::unlinkat(dir, e->d_name, 0);
  }
  ::closedir(d);
}

}  // namespace

void protectFileId(FileId id) {
  std::lock_guard<std::mutex> g(gMu);
  gProtected.push_back(id);
}

bool isProtectedFileId(FileId id) {
  std::lock_guard<std::mutex> g(gMu);
  for (const FileId& p : gProtected)
    if (p == id) return true;
  return false;
}

void clearProtectedFileIds() {
  std::lock_guard<std::mutex> g(gMu);
  gProtected.clear();
}

void setLockedOutputFolder(int dirFd, const std::string& path) {
  std::lock_guard<std::mutex> g(gMu);
  gLockDir = dirFd;
  gLockPath = path;
  gLocked = false;
  gSwept.clear();
}

void beforeCreatingIn(int dir) {
  std::lock_guard<std::mutex> g(gMu);
  if (gLockDir >= 0 && !gLocked) {
    int rc = ::flock(gLockDir, LOCK_EX | LOCK_NB);
    if (rc != 0 && errno == EWOULDBLOCK) {
      // Said on a terminal only: scripted callers (and tests) see the same stderr either way.
      if (::isatty(2))
        std::fprintf(stderr, "gmlrun: waiting for another run writing into '%s' to finish\n", gLockPath.c_str());
      while ((rc = ::flock(gLockDir, LOCK_EX)) != 0 && errno == EINTR) {}
    }
    if (rc != 0 && errno == EBADF)
      gLockDir = -1;  // a write-only folder, opened O_PATH: no lock
    else if (rc != 0)
      throw GeomError("cannot lock the output folder '" + gLockPath + "': " + std::strerror(errno));
    gLocked = gLockDir >= 0;
  }
  struct stat st;
  if (::fstat(dir, &st) != 0) return;
  const FileId id = idOf(st);
  for (const FileId& s : gSwept)
    if (s == id) return;
  gSwept.push_back(id);
  bool locked = false;
  struct stat lst;
  if (gLocked && ::fstat(gLockDir, &lst) == 0) locked = idOf(lst) == id;
  sweep(dir, locked);
}

bool isTemporaryName(const std::string& name, long* pid) {
  // ".NAME.tmp-PID-XXXXXXXXXXXX"
  if (name.size() < 2 || name[0] != '.') return false;
  const size_t t = name.rfind(".tmp-");
  if (t == std::string::npos || t < 2) return false;
  size_t i = t + 5, j = i;
  while (j < name.size() && name[j] >= '0' && name[j] <= '9') ++j;
  if (j == i || j - i > 10 || j >= name.size() || name[j] != '-') return false;
  const std::string rnd = name.substr(j + 1);
  if (rnd.size() != 12) return false;
  for (char c : rnd)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) return false;
  if (pid) *pid = std::stol(name.substr(i, j - i));
  return true;
}

fs::path resolvePath(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  fs::path r = fs::weakly_canonical(abs, ec);
  if (ec) r = abs.lexically_normal();
  return r;
}

bool pathUnder(const fs::path& p, const fs::path& dir) {
  auto pi = p.begin(), di = dir.begin();
  for (; di != dir.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

}  // namespace gk
