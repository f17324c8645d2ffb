// test_safefs.cpp: opens that follow no symlink below a folder handle, regular-file checks, the
// temporary-name pattern, and the sandbox's race-free openRead / openWrite.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "errors.h"
#include "geom.h"
#include "mesh_io.h"
#include "safefs.h"
#include "sandbox.h"
#include "temp_tree.h"

namespace fs = std::filesystem;

namespace {

struct Tree : TempTree {
  Tree() : TempTree("safefs") {
    std::ofstream(root / "in" / "sub" / "a.txt") << "inside\n";
    std::ofstream(root / "other" / "secret") << "outside\n";
    fs::create_directory_symlink(root / "other", root / "in" / "away");
    ::mkfifo((root / "in" / "pipe").c_str(), 0600);
    root = gml::resolvePath(root);
  }
};

}  // namespace

TEST_CASE("openBeneath follows no symlink and never leaves the folder") {
  Tree t;
  gk::Fd dir(::open((t.root / "in").c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
  REQUIRE(dir);
  gk::Fd f(gk::openBeneath(dir.get(), "sub/a.txt", O_RDONLY));
  CHECK(f);
  errno = 0;
  CHECK(gk::openBeneath(dir.get(), "away/secret", O_RDONLY) < 0);  // a symlinked folder on the way
  CHECK(errno == ELOOP);
  CHECK(gk::openBeneath(dir.get(), "../other/secret", O_RDONLY) < 0);
  CHECK(gk::openBeneath(dir.get(), "/etc/passwd", O_RDONLY) < 0);
  // the same without openat2
  gk::Fd g(gk::openBeneathByComponents(dir.get(), "sub/a.txt", O_RDONLY));
  CHECK(g);
  errno = 0;
  CHECK(gk::openBeneathByComponents(dir.get(), "away/secret", O_RDONLY) < 0);
  CHECK(errno == ELOOP);
  CHECK(gk::openBeneathByComponents(dir.get(), "../other/secret", O_RDONLY) < 0);
  fs::create_symlink(t.root / "other" / "secret", t.root / "in" / "sub" / "leaf");
  CHECK(gk::openBeneathByComponents(dir.get(), "sub/leaf", O_RDONLY) < 0);  // the last component too
  CHECK(gk::openBeneath(dir.get(), "sub/leaf", O_RDONLY) < 0);
}

TEST_CASE("inputs are regular files only, and a FIFO does not block") {
  Tree t;
  CHECK_THROWS_AS(gk::openInput((t.root / "in" / "pipe").string()), gk::GeomError);
  CHECK_THROWS_AS(gk::openInput((t.root / "in").string()), gk::GeomError);
  gk::InputFile in = gk::openInput((t.root / "in" / "sub" / "a.txt").string());
  CHECK(in.size == 7);
}

TEST_CASE("the temporaries' name pattern") {
  long pid = 0;
  CHECK(gk::isTemporaryName(".base.stl.tmp-1234-abcdefABC012", &pid));
  CHECK(pid == 1234);
  CHECK_FALSE(gk::isTemporaryName(".base.stl.tmp-1234-0"));            // the old form
  CHECK_FALSE(gk::isTemporaryName("base.stl.tmp-1234-abcdefABC012"));  // not hidden
  CHECK_FALSE(gk::isTemporaryName(".base.stl.tmp--abcdefABC012"));
  CHECK_FALSE(gk::isTemporaryName(".base.stl.tmp-12-abcdefABC01!"));
}

TEST_CASE("the sandbox opens below its folder handles, so a folder swapped for a symlink is not followed") {
  Tree t;
  gml::Sandbox& sb = gml::sandbox();
  sb.clear();
  sb.active = true;
  sb.allowReadDir(t.root / "in");
  sb.allowWriteDir(t.root / "out");
  gk::InputFile in = sb.openRead((t.root / "in" / "sub" / "a.txt").string());
  CHECK(in.size == 7);
  // A FIFO inside is refused (ioerror) at once.
  try {
    sb.openRead((t.root / "in" / "pipe").string());
    CHECK(false);
  } catch (const gml::Error& e) {
    CHECK(e.code == gml::Err::ioerror);
  }
  // The -o folder handle was opened before "out" was replaced by a symlink out: writes go to
  // the folder that was checked (now renamed), never to the symlink's target.
  fs::rename(t.root / "out", t.root / "out.real");
  fs::create_directory_symlink(t.root / "other", t.root / "out");
  gk::OutputPlace place;
  try {
    place = sb.openWrite((t.root / "out" / "x.json").string());
  } catch (const gml::Error&) {}
  if (place.dir) gk::writeFileAtomic((t.root / "out" / "x.json").string(), "{}\n", &place);
  CHECK_FALSE(fs::exists(t.root / "other" / "x.json"));
  sb.clear();
}
