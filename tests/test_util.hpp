#pragma once
// Helpers shared by the test files.

#include <gtest/gtest.h>

#include "hodt/error.hpp"

namespace hodt::test {

/// Runs f, expects it to throw hodt::InputError, and returns the error (a dummy after
/// recording a failure when nothing is thrown).
template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("none");
}

}  // namespace hodt::test
