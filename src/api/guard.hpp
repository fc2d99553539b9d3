// How the public API turns the library's exceptions into silimp::api::Error
// with the program's message and exit status: one place for every entry point.
#pragma once

#include <new>
#include <utility>

#include "core/error.hpp"
#include "core/module.hpp"
#include "silimp/error.hpp"

namespace silimp::api {

template <class F>
decltype(auto) guarded(F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const Error&) {
    throw;
  } catch (const InputError& e) {
    throw Error(e.what(), kExitBadInput);
  } catch (const std::bad_alloc&) {
    throw Error("out of memory", kExitFailure);
  } catch (const std::exception& e) {
    throw Error(e.what(), kExitFailure);
  }
}

}  // namespace silimp::api
