// heap.h: owner of every heap object. Objects are linked in a list and freed by mark and sweep
// from the interpreter's roots; collection runs only between operators, never inside one.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "value.h"

namespace gml {

class Heap {
 public:
  ~Heap();
  template <class O, class... A>
  O* make(A&&... args) {
    O* o = new O(std::forward<A>(args)...);
    o->next = head_;
    head_ = o;
    objects_++;
    account(sizeof(O));
    return o;
  }
  // Records bytes allocated inside an object (string bytes, array elements).
  void account(size_t n) {
    sinceGc_ += n;
    if (sinceGc_ > threshold_) pending = true;
  }
  // Mark from the given roots (objects already marked by the caller via mark()), then sweep.
  void mark(Obj* o) {
    if (o && !o->marked) work_.push_back(o);
  }
  void mark(const Value& v) { pushChild(work_, v); }
  void finishMarkAndSweep();
  size_t liveBytes() const { return live_; }
  // With a memory limit, collect at least every quarter of it, so the limit sees live bytes.
  void capThreshold(size_t bytes) {
    capped_ = bytes;
    threshold_ = std::min(threshold_, bytes);
  }
  size_t objects() const { return objects_; }
  bool pending = false;

 private:
  Obj* head_ = nullptr;
  size_t objects_ = 0;
  size_t sinceGc_ = 0;
  size_t live_ = 0;
  size_t threshold_ = 16u << 20;
  size_t capped_ = SIZE_MAX;
  std::vector<Obj*> work_;
};

}  // namespace gml
