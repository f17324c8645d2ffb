// tempfiles.h: a registry of the temporary files that atomic writes have open, so that SIGINT
// and SIGTERM can remove them before the process dies (a killed run leaves no partial output).
//
// The registry is a fixed table of preallocated slots: registering copies the path into a free
// slot, and the signal handler only walks the table, unlink()s and re-raises the signal, all of
// which is async-signal-safe. Register a temporary BEFORE creating it and unregister it AFTER it
// has been renamed or removed, so that no moment leaves an unregistered file on disk.
#pragma once
#include <cstddef>

namespace gk {

inline constexpr size_t kMaxTempFiles = 64;   // live at once; more are written but not covered
inline constexpr size_t kMaxTempPath = 4096;  // longer paths are not covered either

// Returns a slot number, or -1 when the table is full or the path too long. `dir` is the folder
// handle the name is relative to (AT_FDCWD for a plain path); it must stay open while registered.
int registerTempFile(int dir, const char* name);
int registerTempFile(const char* path);
void unregisterTempFile(int slot);
// How many temporary files are registered now (for tests).
size_t liveTempFiles();

// Installs the SIGINT and SIGTERM handlers (once; a signal the process ignores stays ignored).
// The handler unlinks every registered temporary file, then dies of the same signal (the shell
// reports 128 + signal, e.g. 130 for Ctrl-C, 143 for SIGTERM). SIGXFSZ (a file past ulimit -f) is
// ignored, so the write fails with EFBIG and the writer reports it and removes its temporary.
void installTempFileCleanup();

}  // namespace gk
