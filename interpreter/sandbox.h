// sandbox.h: the file-access policy that every file-opening operator asks before it opens a file
// (run, loadmesh, savemesh, savescene, writejson), in the spirit of Ghostscript's -dSAFER.
//
// gmlrun turns it on for every run (main.cpp): a script may READ under its own folder tree, the
// artefact, the -I folders, the installed scripts folder and the files it wrote itself in this
// run, and WRITE only inside the output folder (-o DIR). Paths are resolved first (absolute, `..` removed, symlinks
// followed, for a file that does not exist yet through its nearest existing parent), so `../`
// tricks, absolute paths and symlinks that lead out are refused with invalidfileaccess. --unsafe
// turns the read and write places off; the artefact is still never overwritten.
//
// Embedders (unit tests, fuzz targets) get an inactive policy unless they configure one.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "safefs.h"

namespace gml {

struct Sandbox {
  bool active = false;                                // false: any path is allowed (except protectedFiles)
  std::vector<std::filesystem::path> readDirs;        // resolved; a file under any of them may be read
  std::vector<std::filesystem::path> readFiles;       // resolved single files (the artefact)
  std::vector<std::filesystem::path> writeDirs;       // resolved; a file under any of them may be written
  std::vector<std::filesystem::path> protectedFiles;  // never written, even when inactive
  // Files this run was allowed to write: a script may read those back, and nothing else of the
  // output folder (which defaults to the current one: reading all of it would open $HOME).
  mutable std::vector<std::filesystem::path> written;
  // Handles of the folders above, opened once when they were added (same order): files are opened
  // relative to them, following no symlink, so a folder switched for a symlink meanwhile is not
  // followed out (issue 22, S3/S4).
  std::vector<std::shared_ptr<gk::Fd>> readDirFds, writeDirFds;
  std::vector<gk::FileId> readFileIds, protectedIds;  // identities of readFiles / protectedFiles

  void clear();
  // Adds a place, resolving it now (it should exist). Duplicates are harmless.
  void allowReadDir(const std::filesystem::path& dir);
  void allowReadFile(const std::filesystem::path& file);
  void allowWriteDir(const std::filesystem::path& dir);
  void protect(const std::filesystem::path& file);

  // Raise invalidfileaccess (through gml::raise) when the path may not be read / written.
  void checkRead(const std::string& path) const;
  void checkWrite(const std::string& path) const;

  // checkRead, then the file opened without a race: below the handle of the folder that allows
  // it, following no symlink on the way (an allowed symlink is resolved before), or, for the
  // artefact, checked by identity after the open. Only a regular file is returned (a FIFO or a
  // device gives ioerror, never a hang). Inactive: opened as it is, regular files only.
  gk::InputFile openRead(const std::string& path) const;
  // checkWrite, then the folder the file goes in, opened below the -o folder's handle.
  gk::OutputPlace openWrite(const std::string& path) const;

  // A one-line list of the places, for messages and --help: "the script's folder 'a', ...".
  std::string describeRead() const;
  std::string describeWrite() const;
};

// The process's policy (one interpreter per process in gmlrun; the operators consult this).
Sandbox& sandbox();

// The one path resolver (ops/system/safefs.h), also the glTF reader's.
using gk::pathUnder;
using gk::resolvePath;

}  // namespace gml
