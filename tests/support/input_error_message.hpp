// Test helper: the message of the InputError that a callable throws, or "" if it throws none.
#pragma once

#include <string>

#include "quakerail/common/error.hpp"

namespace quakerail::test {

template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace quakerail::test
