// heap.cpp: mark and sweep. Marking is iterative (an explicit work list), so deeply nested
// arrays or dictionaries cannot overflow the C++ stack.
#include "heap.h"

#include <algorithm>

namespace gml {

Heap::~Heap() {
  while (head_) {
    Obj* n = head_->next;
    delete head_;
    head_ = n;
  }
}

void Heap::finishMarkAndSweep() {
  while (!work_.empty()) {
    Obj* o = work_.back();
    work_.pop_back();
    if (o->marked) continue;
    o->marked = true;
    o->trace(work_);
  }
  size_t live = 0, count = 0;
  Obj** link = &head_;
  while (Obj* o = *link) {
    if (o->marked) {
      o->marked = false;
      live += o->bytes();
      count++;
      link = &o->next;
    } else {
      *link = o->next;
      delete o;
    }
  }
  live_ = live;
  objects_ = count;
  sinceGc_ = 0;
  pending = false;
  // Collect again after allocating as much as is live now (at least 16 MB): amortised O(1).
  threshold_ = std::min(std::max<size_t>(16u << 20, live), capped_);
}

}  // namespace gml
