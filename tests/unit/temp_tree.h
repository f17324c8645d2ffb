// temp_tree.h: the folder tree the file-access tests (test_safefs.cpp, test_sandbox.cpp) work in:
// ROOT/in/sub, ROOT/out and ROOT/other (the place outside), made afresh, removed at the end.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

struct TempTree {
  std::filesystem::path root;
  // tag names the test file, so two test processes never share a tree.
  explicit TempTree(const std::string& tag)
      : root(std::filesystem::temp_directory_path() / ("gml_" + tag + "_unit_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root / "in" / "sub");
    std::filesystem::create_directories(root / "out");
    std::filesystem::create_directories(root / "other");
  }
  ~TempTree() { std::filesystem::remove_all(root); }
  TempTree(const TempTree&) = delete;
  TempTree& operator=(const TempTree&) = delete;
};
