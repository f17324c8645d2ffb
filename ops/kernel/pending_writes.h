// pending_writes.h: a file written on a thread of its own while the script goes on (a frame's 3MF
// is zipped while its preview is drawn). One such write at a time, keyed by its target's resolved
// path: whoever reads or writes that path next waits for it (the sandbox does), a new one waits
// for the last, and the run waits for it before it ends. The write makes its file atomically
// (writeFileAtomic): until it has ended the target holds what it held before, and after an error
// it still does. Called from the interpreter's thread only.
#pragma once
#include <functional>
#include <string>

namespace gk {

// Whether writers may go to the background (gmlrun turns it on for a script run, not the REPL,
// where a file should be there when its line returns; embedders keep it off).
void allowBackgroundWrites(bool on);
bool backgroundWritesAllowed();

// Waits for the write under way (rethrowing its error), then starts job, which writes the file
// that key names, on a thread of its own.
void startWrite(const std::string& key, std::function<void()> job);
// Whether a write is under way (not yet waited for).
bool writePending();
// Waits for the write under way when it is key's (any when key is empty); rethrows its error
// (GeomError "cannot write 'PATH': WHY", as the writer threw it; any other exception becomes one).
void waitWrite(const std::string& key = "");

}  // namespace gk
