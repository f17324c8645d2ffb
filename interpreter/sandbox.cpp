// sandbox.cpp: the file-access policy (see sandbox.h).
#include "sandbox.h"

#include <algorithm>

#include "errors.h"

namespace fs = std::filesystem;

namespace gml {

Sandbox& sandbox() {
  static Sandbox s;
  return s;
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
  std::error_code ec;
  if (a == b) return true;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

}  // namespace

void Sandbox::allowReadDir(const fs::path& dir) { addUnique(readDirs, resolvePath(dir)); }
void Sandbox::allowReadFile(const fs::path& file) { addUnique(readFiles, resolvePath(file)); }
void Sandbox::allowWriteDir(const fs::path& dir) { addUnique(writeDirs, resolvePath(dir)); }
void Sandbox::protect(const fs::path& file) { addUnique(protectedFiles, resolvePath(file)); }

std::string Sandbox::describeRead() const { return list(readDirs, readFiles); }
std::string Sandbox::describeWrite() const { return list(writeDirs, {}); }

void Sandbox::checkRead(const std::string& path) const {
  if (!active) return;
  const fs::path r = resolvePath(path);
  for (auto& f : readFiles)
    if (sameFile(r, f)) return;
  for (auto& d : readDirs)
    if (pathUnder(r, d)) return;
  for (auto& f : written)
    if (r == f) return;
  raise(Err::invalidfileaccess, "reading '" + path + "' (" + r.string() + ") is not allowed: scripts may read only under " +
                                    describeRead() + " and the files they wrote; add -I DIR, or run with --unsafe");
}

void Sandbox::checkWrite(const std::string& path) const {
  const fs::path r = resolvePath(path);
  for (auto& f : protectedFiles)
    if (sameFile(r, f)) raise(Err::invalidfileaccess, "writing '" + path + "' is not allowed: it is the input artefact, which is never overwritten");
  if (!active) return;
  for (auto& d : writeDirs)
    if (pathUnder(r, d) && r != d) {
      addUnique(written, r);
      return;
    }
  raise(Err::invalidfileaccess, "writing '" + path + "' (" + r.string() + ") is not allowed: scripts may write only inside " +
                                    describeWrite() + " (the -o folder), or run with --unsafe");
}

}  // namespace gml
