// The error convention of the shims that return an int (autocast, optim, dropout, pool): 0 on
// success, -1 on a C++ exception, whose message the shim's *_last_error() returns (valid until
// the next failing call of any shim on the thread: build.rs compiles the shims as one
// translation unit, so they share it). No exception crosses into Rust.
#pragma once

#include <exception>
#include <string>

namespace {
thread_local std::string last_error;

template <class F>
int guarded(F f) {
  try {
    f();
    return 0;
  } catch (const std::exception& e) {
    last_error = e.what();
  } catch (...) {
    last_error = "unknown C++ exception";
  }
  return -1;
}
}  // namespace
