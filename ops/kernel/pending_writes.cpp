// pending_writes.cpp: the one background write (pending_writes.h).
#include "pending_writes.h"

#include <exception>
#include <memory>
#include <thread>

#include "geom.h"

namespace gk {
namespace {

struct Pending {
  std::string key;
  std::exception_ptr error;  // set by the thread before it ends; read after the join
  std::thread thread;
};

bool gAllowed = false;
struct Slot {
  std::unique_ptr<Pending> p;
  // Should a run end without waiting (std::exit), the thread is still joined, not left to
  // std::terminate; its error then goes unreported, as the run's own did.
  ~Slot() {
    if (p && p->thread.joinable()) p->thread.join();
  }
} gSlot;

}  // namespace

void allowBackgroundWrites(bool on) { gAllowed = on; }
bool backgroundWritesAllowed() { return gAllowed; }

bool writePending() { return gSlot.p != nullptr; }

void waitWrite(const std::string& key) {
  if (!gSlot.p || (!key.empty() && key != gSlot.p->key)) return;
  std::unique_ptr<Pending> p = std::move(gSlot.p);
  p->thread.join();
  if (p->error) std::rethrow_exception(p->error);
}

void startWrite(const std::string& key, std::function<void()> job) {
  waitWrite();
  auto p = std::make_unique<Pending>();
  p->key = key;
  Pending* raw = p.get();
  p->thread = std::thread([raw, job = std::move(job)] {
    try {
      job();
    } catch (const GeomError&) {
      raw->error = std::current_exception();
    } catch (const std::exception& e) {  // std::bad_alloc, mostly: said as the writers say errors
      raw->error = std::make_exception_ptr(GeomError("cannot write '" + raw->key + "': " + e.what()));
    } catch (...) {
      raw->error = std::make_exception_ptr(GeomError("cannot write '" + raw->key + "': an unknown error"));
    }
  });
  gSlot.p = std::move(p);
}

}  // namespace gk
