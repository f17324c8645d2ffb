// test_pending_writes.cpp: the background write (pending_writes.h): the job runs on a thread of
// its own, a wait for another path leaves it running, a wait for its path (or any) joins it and
// rethrows its error once, and a new write waits for the last.
#include <doctest/doctest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <thread>

#include "geom.h"
#include "pending_writes.h"

using namespace gk;

TEST_CASE("pending writes: one job on its own thread, waited for by its path, its error rethrown once") {
  REQUIRE_FALSE(writePending());
  std::promise<void> go;
  std::shared_future<void> released = go.get_future().share();
  std::atomic<bool> done{false};
  std::thread::id where;
  startWrite("/out/a.3mf", [&] {
    released.wait();
    where = std::this_thread::get_id();
    done = true;
  });
  CHECK(writePending());
  waitWrite("/out/b.3mf");  // another path: not waited for
  CHECK(writePending());
  CHECK_FALSE(done);
  go.set_value();
  waitWrite("/out/a.3mf");
  CHECK(done);
  CHECK(where != std::this_thread::get_id());
  CHECK_FALSE(writePending());

  startWrite("/out/a.3mf", [] { throw GeomError("cannot write '/out/a.3mf': disk full"); });
  CHECK_THROWS_WITH_AS(waitWrite(), "cannot write '/out/a.3mf': disk full", GeomError);
  CHECK_NOTHROW(waitWrite());  // said once

  // another exception comes back as GeomError naming the path; a new write waits for the last
  startWrite("/out/c.3mf", [] { throw std::bad_alloc(); });
  CHECK_THROWS_AS(startWrite("/out/d.3mf", [] {}), GeomError);
  CHECK_FALSE(writePending());  // the new one did not start after the last one's error
  std::atomic<int> order{0};
  int first = 0, second = 0;
  startWrite("/out/e.3mf", [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    first = ++order;
  });
  startWrite("/out/f.3mf", [&] { second = ++order; });
  waitWrite();
  CHECK(first == 1);
  CHECK(second == 2);
}
