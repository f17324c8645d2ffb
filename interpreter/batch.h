// batch.h: several artefacts on one command line. Each is framed by its own gmlrun process (the
// same script and options, one artefact), as many at once as there are cores; then one summary
// table, and exit status 2 naming every artefact that failed.
#pragma once
#include <string>
#include <vector>

namespace gml {

struct BatchSpec {
  std::string exe;  // this program, to run once per artefact
  std::string script;
  std::vector<std::string> artefacts;  // two or more
  std::vector<std::string> options;    // every other argument, as given (-D, -o, -I, limits...)
  std::string outdir = ".";
  unsigned jobs = 0;  // processes at once; 0: the cores
};

// Whether these positional arguments (after the script) are a batch: two or more, each naming a
// mesh file by its extension.
bool isBatch(const std::vector<std::string>& artefacts);

// The output stem of each artefact: its file stem, made distinct ("x", "x-2", ...) where two
// artefacts share one.
std::vector<std::string> batchStems(const std::vector<std::string>& artefacts);

// Runs the batch; returns the exit status (0 when every artefact framed, else 2; 130/143 when
// interrupted).
int runBatch(const BatchSpec& spec);

}  // namespace gml
