// sandbox.cpp: the file-access policy (see sandbox.h).
#include "sandbox.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "errors.h"
#include "geom.h"
#include "pending_writes.h"

namespace fs = std::filesystem;

namespace gml {

Sandbox& sandbox() {
  static Sandbox s;
  return s;
}

namespace {

void addUnique(std::vector<fs::path>& v, const fs::path& p) {
  if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
}

std::string list(const std::vector<fs::path>& dirs, const std::vector<fs::path>& files) {
  std::string s;
  for (auto& d : dirs) s += (s.empty() ? "'" : ", '") + d.string() + "/'";
  for (auto& f : files) s += (s.empty() ? "'" : ", '") + f.string() + "'";
  return s.empty() ? "(none)" : s;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  struct stat sa, sb;
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

namespace {

// Adds a folder and its handle (opened now, once), unless it is there already.
void addDir(std::vector<fs::path>& dirs, std::vector<std::shared_ptr<gk::Fd>>& fds, const fs::path& dir, int flags) {
  const fs::path r = resolvePath(dir);
  if (std::find(dirs.begin(), dirs.end(), r) != dirs.end()) return;
  dirs.push_back(r);
  int fd = ::open(r.c_str(), flags | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 && errno == EACCES && flags != O_PATH)
    fd = ::open(r.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);  // write-only: no lock
  fds.push_back(std::make_shared<gk::Fd>(fd));
}

gk::FileId statId(const fs::path& p) {
  struct stat st;
  if (::stat(p.c_str(), &st) != 0) return {};
  return gk::idOf(st);
}

[[noreturn]] void ioFail(const std::string& what, const std::string& path, int err) {
  raise(Err::ioerror,
        "cannot " + what + " '" + path + "': " +
            (err == ELOOP || err == EXDEV ? std::string("the path changed while it was opened (a symlink on the way)")
             : err == ENOENT              ? std::string("no such file")
                                          : std::string(std::strerror(err))));
}

gk::InputFile checked(gk::InputFile in, const std::string& path) {
  try {
    gk::checkInput(in, path);
  } catch (const gk::GeomError& e) {
    raise(Err::ioerror, e.what());
  }
  return in;
}

constexpr int kReadFlags = O_RDONLY | O_NONBLOCK | O_NOCTTY;

}  // namespace

void Sandbox::clear() {
  *this = Sandbox{};
  gk::clearProtectedFileIds();
}

void Sandbox::allowReadDir(const fs::path& dir) { addDir(readDirs, readDirFds, dir, O_PATH); }
void Sandbox::allowReadFile(const fs::path& file) {
  const fs::path r = resolvePath(file);
  if (std::find(readFiles.begin(), readFiles.end(), r) != readFiles.end()) return;
  readFiles.push_back(r);
  readFileIds.push_back(statId(r));
}
// O_RDONLY, not O_PATH: the -o folder's handle is also the one writers flock().
void Sandbox::allowWriteDir(const fs::path& dir) { addDir(writeDirs, writeDirFds, dir, O_RDONLY); }
void Sandbox::protect(const fs::path& file) {
  const fs::path r = resolvePath(file);
  addUnique(protectedFiles, r);
  const gk::FileId id = statId(r);
  protectedIds.push_back(id);
  if (id.ino) gk::protectFileId(id);  // the writers refuse to replace it, by identity
}

std::string Sandbox::describeRead() const { return list(readDirs, readFiles); }
std::string Sandbox::describeWrite() const { return list(writeDirs, {}); }

namespace {
// A file written in the background (pending_writes.h) is waited for before it is read or written
// again; its error is raised here.
void waitForWrite(const std::string& path) {
  if (!gk::writePending()) return;
  try {
    gk::waitWrite(resolvePath(path).string());
  } catch (const gk::GeomError& e) {
    raise(Err::ioerror, e.what());
  }
}
}  // namespace

void Sandbox::checkRead(const std::string& path) const {
  waitForWrite(path);
  if (!active) return;
  const fs::path r = resolvePath(path);
  for (auto& f : readFiles)
    if (sameFile(r, f)) return;
  for (auto& d : readDirs)
    if (pathUnder(r, d)) return;
  for (auto& f : written)
    if (r == f) return;
  raise(Err::invalidfileaccess, "reading '" + path + "' (" + r.string() +
                                    ") is not allowed: scripts may read only under " + describeRead() +
                                    " and the files they wrote; add -I DIR, or run with --unsafe");
}

void Sandbox::checkWrite(const std::string& path) const {
  waitForWrite(path);
  const fs::path r = resolvePath(path);
  const gk::FileId rid = statId(r);
  bool prot = rid.ino && std::find(protectedIds.begin(), protectedIds.end(), rid) != protectedIds.end();
  for (auto& f : protectedFiles) prot = prot || r == f;
  if (prot)
    raise(Err::invalidfileaccess,
          "writing '" + path + "' is not allowed: it is the input artefact, which is never overwritten");
  if (!active) return;
  for (auto& d : writeDirs)
    if (pathUnder(r, d) && r != d) {
      addUnique(written, r);
      return;
    }
  raise(Err::invalidfileaccess, "writing '" + path + "' (" + r.string() +
                                    ") is not allowed: scripts may write only inside " + describeWrite() +
                                    " (the -o folder), or run with --unsafe");
}

gk::InputFile Sandbox::openRead(const std::string& path) const {
  checkRead(path);
  gk::InputFile in;
  const fs::path r = resolvePath(path);
  auto fail = [&](int err) { ioFail("read", path, err); };
  if (!active) {
    try {
      return gk::openInput(path);
    } catch (const gk::GeomError& e) {
      raise(Err::ioerror, e.what());
    }
  }
  // Below an allowed folder (or the -o folder, for a file this run wrote): relative to its handle.
  auto below = [&](const fs::path& dir, const std::shared_ptr<gk::Fd>& fd) -> bool {
    if (!fd || !*fd || !pathUnder(r, dir) || r == dir) return false;
    const fs::path rel = r.lexically_relative(dir);
    const int f = gk::openBeneath(fd->get(), rel, kReadFlags);
    if (f < 0) fail(errno);
    in.fd = gk::Fd(f);
    const fs::path parent = rel.parent_path();
    in.dir = gk::Fd(parent.empty() ? ::openat(fd->get(), ".", O_PATH | O_DIRECTORY | O_CLOEXEC)
                                   : gk::openBeneath(fd->get(), parent, O_PATH | O_DIRECTORY));
    return true;
  };
  for (size_t k = 0; k < readDirs.size(); ++k)
    if (below(readDirs[k], readDirFds[k])) return checked(std::move(in), path);
  for (auto& f : written)
    if (r == f)
      for (size_t k = 0; k < writeDirs.size(); ++k)
        if (below(writeDirs[k], writeDirFds[k])) return checked(std::move(in), path);
  // The artefact (wherever it lies): the resolved path opened with no symlink on the way, then
  // its identity compared with the one recorded at start-up.
  for (size_t k = 0; k < readFiles.size(); ++k) {
    if (!sameFile(r, readFiles[k])) continue;
    gk::Fd root(::open("/", O_PATH | O_DIRECTORY | O_CLOEXEC));
    const int f = gk::openBeneath(root.get(), r.relative_path(), kReadFlags);
    if (f < 0) fail(errno);
    in.fd = gk::Fd(f);
    struct stat st;
    if (::fstat(f, &st) != 0 || !(gk::idOf(st) == readFileIds[k])) fail(EXDEV);
    const fs::path parent = r.relative_path().parent_path();
    in.dir = gk::Fd(parent.empty() ? ::dup(root.get()) : gk::openBeneath(root.get(), parent, O_PATH | O_DIRECTORY));
    return checked(std::move(in), path);
  }
  // checkRead allowed it, yet no place holds it now: it moved. (ioFail, not fail: a lambda is not
  // [[noreturn]], and the function must not seem to end without a value.)
  ioFail("read", path, EXDEV);
}

gk::OutputPlace Sandbox::openWrite(const std::string& path) const {
  checkWrite(path);
  if (!active) {
    try {
      return gk::outputPlaceOf(path);
    } catch (const gk::GeomError& e) {
      raise(Err::ioerror, e.what());
    }
  }
  const fs::path r = resolvePath(path);
  for (size_t k = 0; k < writeDirs.size(); ++k) {
    const fs::path& dir = writeDirs[k];
    if (!writeDirFds[k] || !*writeDirFds[k] || !pathUnder(r, dir) || r == dir) continue;
    const fs::path rel = r.lexically_relative(dir);
    gk::OutputPlace o;
    o.name = rel.filename().string();
    const fs::path parent = rel.parent_path();
    const int f = parent.empty() ? ::dup(writeDirFds[k]->get())
                                 : gk::openBeneath(writeDirFds[k]->get(), parent, O_PATH | O_DIRECTORY);
    if (f < 0) ioFail("write", path, errno);
    o.dir = gk::Fd(f);
    return o;
  }
  ioFail("write", path, EXDEV);
}

}  // namespace gml
