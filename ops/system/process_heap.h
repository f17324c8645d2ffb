// process_heap.h: how gmlrun (and the C++ benchmarks, to measure what it runs) set up glibc's
// heap at start-up. See process_heap.cpp for the measurements.
#pragma once

namespace gk {

// Transparent huge pages for the heap and no returning of freed memory to the system. Call it
// first thing in main, before threads start. GMLRUN_PLAIN_HEAP=1 in the environment skips it.
void setUpProcessHeap();

}  // namespace gk
