// libtorch's op-level profiler (Kineto, CPU activities), which tch does not expose:
// `planmae bench --profile` (src/train/profile.rs). It records the ops the calling thread runs
// (on the CPU, backward runs on the calling thread too), writes libtorch's Chrome trace and
// sums each op's self time (its time less that of the ops it called) into a table, so that the
// question "where does a training step go" has an answer per kernel, not per module.
#include <torch/csrc/autograd/profiler_kineto.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "guard.h"

namespace prof = torch::autograd::profiler;
namespace impl = torch::profiler::impl;

namespace {
struct Row {
  std::string name;
  int64_t calls = 0;
  int64_t self_ns = 0;
  int64_t total_ns = 0;
};

std::vector<Row> table;
bool with_shapes = false;

std::string shapes_of(const prof::KinetoEvent& e) {
  std::ostringstream s;
  s << '[';
  auto shapes = e.shapes();
  for (size_t i = 0; i < shapes.size(); ++i) {
    if (i) s << ", ";
    s << '[';
    for (size_t j = 0; j < shapes[i].size(); ++j) s << (j ? "," : "") << shapes[i][j];
    s << ']';
  }
  s << ']';
  return s.str();
}

// Self time: per thread, events sorted by start (longest first on ties) nest like a stack;
// an event's self time is its duration less its direct children's.
void summarise(const std::vector<prof::KinetoEvent>& events) {
  std::map<uint64_t, std::vector<const prof::KinetoEvent*>> by_thread;
  for (const auto& e : events) {
    if (e.deviceType() == c10::DeviceType::CPU && !e.isAsync()) {
      by_thread[e.startThreadId()].push_back(&e);
    }
  }
  std::map<std::string, Row> rows;
  for (auto& [tid, evs] : by_thread) {
    std::sort(evs.begin(), evs.end(), [](auto* a, auto* b) {
      return a->startNs() != b->startNs() ? a->startNs() < b->startNs()
                                          : a->durationNs() > b->durationNs();
    });
    std::vector<std::pair<const prof::KinetoEvent*, int64_t>> stack;  // event, children ns
    auto close = [&](const prof::KinetoEvent* e, int64_t children) {
      auto key = with_shapes ? e->name() + " " + shapes_of(*e) : e->name();
      auto& r = rows[key];
      r.name = key;
      r.calls += 1;
      r.total_ns += static_cast<int64_t>(e->durationNs());
      r.self_ns += std::max<int64_t>(0, static_cast<int64_t>(e->durationNs()) - children);
    };
    for (auto* e : evs) {
      while (!stack.empty() && stack.back().first->endNs() <= e->startNs()) {
        auto [done, children] = stack.back();
        stack.pop_back();
        close(done, children);
        if (!stack.empty()) stack.back().second += done->durationNs();
      }
      stack.emplace_back(e, 0);
    }
    while (!stack.empty()) {
      auto [done, children] = stack.back();
      stack.pop_back();
      close(done, children);
      if (!stack.empty()) stack.back().second += done->durationNs();
    }
  }
  table.clear();
  for (auto& [k, r] : rows) table.push_back(r);
  std::sort(table.begin(), table.end(),
            [](const Row& a, const Row& b) { return a.self_ns > b.self_ns; });
}
}  // namespace

extern "C" {

const char* planmae_profiler_last_error() { return last_error.c_str(); }

// Starts recording the calling thread's ops; `shapes` != 0 also records input shapes (and
// then keys the table by op and shapes).
int planmae_profiler_start(int shapes) {
  return guarded([&] {
    with_shapes = shapes != 0;
    impl::ProfilerConfig cfg(impl::ProfilerState::KINETO, with_shapes);
    std::set<impl::ActivityType> acts{impl::ActivityType::CPU};
    prof::prepareProfiler(cfg, acts);
    prof::enableProfiler(cfg, acts);
  });
}

// Stops recording, writes the Chrome trace to `trace` (unless null) and makes the self-time
// table, whose row count goes to *rows.
int planmae_profiler_stop(const char* trace, int64_t* rows) {
  return guarded([&] {
    auto result = prof::disableProfiler();
    summarise(result->events());
    if (trace) result->save(trace);
    *rows = static_cast<int64_t>(table.size());
  });
}

// Row `i` of the last table, by self time descending; `name` lives until the next stop.
int planmae_profiler_row(int64_t i, const char** name, int64_t* calls, int64_t* self_ns,
                         int64_t* total_ns) {
  return guarded([&] {
    const auto& r = table.at(static_cast<size_t>(i));
    *name = r.name.c_str();
    *calls = r.calls;
    *self_ns = r.self_ns;
    *total_ns = r.total_ns;
  });
}

}  // extern "C"
