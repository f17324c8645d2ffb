// test_sandbox.cpp: the file-access policy's path rules and the temporary-file registry.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "errors.h"
#include "sandbox.h"
#include "tempfiles.h"
#include "temp_tree.h"

namespace fs = std::filesystem;
using gml::Sandbox;

namespace {

struct Tree : TempTree {
  Tree() : TempTree("sandbox") {
    std::ofstream(root / "in" / "a.gml") << "1\n";
    std::ofstream(root / "other" / "secret") << "x\n";
    fs::create_symlink(root / "other" / "secret", root / "in" / "link");
    root = gml::resolvePath(root);
  }
};

bool refused(const std::function<void()>& f) {
  try {
    f();
  } catch (const gml::Error& e) {
    return e.code == gml::Err::invalidfileaccess;
  }
  return false;
}

}  // namespace

TEST_CASE("pathUnder compares whole components") {
  CHECK(gml::pathUnder("/a/b/c", "/a/b"));
  CHECK(gml::pathUnder("/a/b", "/a/b"));
  CHECK_FALSE(gml::pathUnder("/a/bc", "/a/b"));
  CHECK_FALSE(gml::pathUnder("/a", "/a/b"));
  CHECK(gml::pathUnder("/a/b/c", "/"));
}

TEST_CASE("the sandbox: reads under its folders, writes inside the output folder, follows symlinks") {
  Tree t;
  Sandbox sb;
  sb.active = true;
  sb.allowReadDir(t.root / "in");
  sb.allowWriteDir(t.root / "out");
  sb.checkRead((t.root / "in" / "a.gml").string());
  sb.checkRead((t.root / "in" / "sub" / ".." / "a.gml").string());
  CHECK(refused([&] { sb.checkRead((t.root / "in" / ".." / "other" / "secret").string()); }));
  CHECK(refused([&] { sb.checkRead((t.root / "in" / "link").string()); }));
  CHECK(refused([&] { sb.checkRead("/etc/passwd"); }));
  sb.checkWrite((t.root / "out" / "new.stl").string());
  CHECK(refused([&] { sb.checkWrite((t.root / "out").string()); }));  // the folder itself
  CHECK(refused([&] { sb.checkWrite((t.root / "out" / ".." / "x.stl").string()); }));
  CHECK(refused([&] { sb.checkWrite((t.root / "in" / "x.stl").string()); }));
  sb.allowReadFile(t.root / "other" / "secret");
  sb.checkRead((t.root / "in" / "link").string());  // now the link's target is allowed

  Sandbox off;  // inactive: anything, but a protected file is still never written
  off.checkRead("/etc/passwd");
  off.checkWrite((t.root / "other" / "x").string());
  off.protect(t.root / "other" / "secret");
  CHECK(refused([&] { off.checkWrite((t.root / "in" / "link").string()); }));
}

TEST_CASE("the temporary-file registry counts what is live") {
  const size_t before = gk::liveTempFiles();
  int a = gk::registerTempFile("/tmp/.x.tmp-1");
  int b = gk::registerTempFile("/tmp/.y.tmp-2");
  CHECK(a >= 0);
  CHECK(b >= 0);
  CHECK(a != b);
  CHECK(gk::liveTempFiles() == before + 2);
  gk::unregisterTempFile(a);
  gk::unregisterTempFile(b);
  CHECK(gk::liveTempFiles() == before);
  std::string longPath(gk::kMaxTempPath + 10, 'x');
  CHECK(gk::registerTempFile(longPath.c_str()) == -1);
}
