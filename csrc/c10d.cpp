// libtorch's c10d for data-parallel training (src/train/dist.rs wraps it): a c10d::TCPStore
// rendezvous, a c10d::ProcessGroupGloo for host tensors and, in a CUDA build, a
// c10d::ProcessGroupNCCL for device tensors (torch's "cpu:gloo,cuda:nccl"), with in-place
// all-reduce (sum), broadcast, barrier and a store-based roll call that names the ranks that
// are gone. tch exposes none of c10d.
//
// PLANMAE_NCCL is defined by build.rs when libtorch has its CUDA libraries and NCCL's header is
// next to them (scripts/setup.sh --cuda); ProcessGroupNCCL lives in libtorch_cuda.so.
//
// Every entry point catches C++ exceptions and returns the message as a malloc'd string
// (NULL on success) that the caller frees with pm_dist_free_str; nothing throws into Rust.
// Tensors arrive as torch-sys handles (`at::Tensor*`), contiguous and dense.
//
// The wheel ships ProcessGroupGloo.hpp but not the Gloo headers it includes: csrc/gloo-stub
// declares what the header names (all of it held behind pointers), so the class layout is the
// library's own; only functions compiled into libtorch_cpu.so are called.
#ifndef USE_C10D_GLOO
#define USE_C10D_GLOO 1
#endif

#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#ifdef PLANMAE_NCCL
#ifndef USE_C10D_NCCL
#define USE_C10D_NCCL 1
#endif
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

struct PmDist {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
  // Set when NCCL was asked for: collectives on CUDA tensors go through it.
  c10::intrusive_ptr<c10d::Backend> nccl;
  int rank;
  int world;
};

static char* dup_str(const std::string& s) {
  char* p = static_cast<char*>(std::malloc(s.size() + 1));
  if (p != nullptr) {
    std::memcpy(p, s.c_str(), s.size() + 1);
  }
  return p;
}

template <class F>
static char* guarded_msg(F&& f) {
  try {
    f();
    return nullptr;
  } catch (const std::exception& e) {
    return dup_str(e.what());
  } catch (...) {
    return dup_str("unknown C++ exception in c10d");
  }
}

// The backend for `t`: NCCL for a CUDA tensor when there is one, else Gloo.
static c10d::Backend& backend_for(PmDist* d, const at::Tensor& t) {
  if (t.is_cuda() && d->nccl) {
    return *d->nccl;
  }
  return *d->group;
}

static std::string alive_key(int rank) {
  return "planmae/alive/" + std::to_string(rank);
}

extern "C" {

void pm_dist_free_str(char* s) {
  std::free(s);
}

// 1 when this build can make an NCCL group (see PLANMAE_NCCL above).
int pm_dist_has_nccl() {
#ifdef PLANMAE_NCCL
  return 1;
#else
  return 0;
#endif
}

// Rendezvous at host:port (`is_server`: this process hosts the TCPStore; `prefix`, when
// non-empty, namespaces the keys, as torchrun's agent store needs), then a Gloo group of
// `world` ranks. Gloo binds to `iface` when non-empty, else to `bind_host` when non-empty, else
// to this machine's hostname. `timeout_ms` bounds the rendezvous and every collective.
// `nccl`: also an NCCL group over the same store (an error in a build without it); each rank
// must then own its GPU (NCCL refuses two ranks on one device).
char* pm_dist_new(
    const char* host,
    int port,
    int rank,
    int world,
    int is_server,
    const char* prefix,
    const char* iface,
    const char* bind_host,
    int64_t timeout_ms,
    int threads,
    int nccl,
    PmDist** out) {
  *out = nullptr;
  return guarded_msg([&] {
    const std::chrono::milliseconds timeout(timeout_ms);
    c10d::TCPStoreOptions so;
    so.port = static_cast<std::uint16_t>(port);
    so.isServer = is_server != 0;
    so.numWorkers = static_cast<std::size_t>(world);
    so.waitWorkers = true; // every rank counts itself in; the server waits for all
    so.timeout = timeout;
    c10::intrusive_ptr<c10d::Store> store =
        c10::make_intrusive<c10d::TCPStore>(std::string(host), so);
    if (prefix != nullptr && prefix[0] != '\0') {
      store = c10::make_intrusive<c10d::PrefixStore>(std::string(prefix), store);
    }
    auto opts = c10d::ProcessGroupGloo::Options::create(timeout);
    if (iface != nullptr && iface[0] != '\0') {
      opts->devices.push_back(
          c10d::ProcessGroupGloo::createDeviceForInterface(std::string(iface)));
    } else if (bind_host != nullptr && bind_host[0] != '\0') {
      opts->devices.push_back(
          c10d::ProcessGroupGloo::createDeviceForHostname(std::string(bind_host)));
    } else {
      opts->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    }
    opts->threads = threads > 0 ? threads : 1;
    auto pg = c10::make_intrusive<c10d::ProcessGroupGloo>(store, rank, world, opts);
    c10::intrusive_ptr<c10d::Backend> nccl_pg;
    if (nccl != 0) {
#ifdef PLANMAE_NCCL
      // A blocking wait throws after the timeout (and the roll call can name the lost rank)
      // instead of NCCL's watchdog tearing the process down.
      setenv("TORCH_NCCL_BLOCKING_WAIT", "1", 0);
      auto no = c10d::ProcessGroupNCCL::Options::create();
      no->timeout = timeout;
      nccl_pg = c10::make_intrusive<c10d::ProcessGroupNCCL>(
          c10::make_intrusive<c10d::PrefixStore>("planmae/nccl", store), rank, world, no);
#else
      throw std::runtime_error("this planmae was built without NCCL (scripts/setup.sh --cuda)");
#endif
    }
    *out = new PmDist{store, pg, nccl_pg, rank, world};
  });
}

void pm_dist_free(PmDist* d) {
  try {
    delete d;
  } catch (...) {
  }
}

// t += the same tensor of every other rank (in place), blocking until done.
char* pm_dist_all_reduce_sum(PmDist* d, at::Tensor* t) {
  return guarded_msg([&] {
    std::vector<at::Tensor> ts{*t};
    c10d::AllreduceOptions o;
    o.reduceOp = c10d::ReduceOp::SUM;
    backend_for(d, *t).allreduce(ts, o)->wait();
  });
}

// t = root's t on every rank (in place).
char* pm_dist_broadcast(PmDist* d, at::Tensor* t, int root) {
  return guarded_msg([&] {
    std::vector<at::Tensor> ts{*t};
    c10d::BroadcastOptions o;
    o.rootRank = root;
    o.rootTensor = 0;
    backend_for(d, *t).broadcast(ts, o)->wait();
  });
}

char* pm_dist_barrier(PmDist* d) {
  return guarded_msg([&] { d->group->barrier(c10d::BarrierOptions())->wait(); });
}

// After a failed collective: posts this rank as alive in the store, waits up to `wait_ms` for
// the others to post, and writes the ranks that did not into `lost` (room for `world`),
// their count into `n_lost`. An unreachable store (its host, rank 0 or torchrun's agent, is
// gone) is an error.
char* pm_dist_lost_ranks(PmDist* d, int64_t wait_ms, int32_t* lost, int32_t* n_lost) {
  *n_lost = 0;
  return guarded_msg([&] {
    d->store->set(alive_key(d->rank), std::vector<uint8_t>{1});
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
    std::vector<int> missing;
    for (;;) {
      missing.clear();
      for (int r = 0; r < d->world; ++r) {
        if (!d->store->check({alive_key(r)})) {
          missing.push_back(r);
        }
      }
      if (missing.empty() || std::chrono::steady_clock::now() >= deadline) {
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    for (int r : missing) {
      lost[(*n_lost)++] = r;
    }
  });
}

} // extern "C"
