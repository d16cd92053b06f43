// Shared by the libFuzzer targets: what counts as an accepted rejection.
//
// A target feeds its input to a reader. The reader may accept it, or reject it with
// quakerail::InputError (the documented way to refuse bad input; the CLI turns it into exit
// code 2 and the message). Anything else is a bug: a sanitizer report, a crash, a hang (the
// -timeout of scripts/fuzz.sh), or any other exception, which escapes the target and aborts the
// run (libFuzzer reports it as a crash with its input saved as crash-*).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "quakerail/common/error.hpp"

namespace quakerail::fuzz {

/// Calls f(); returns normally if it succeeded or threw InputError. An InputError must carry at
/// least one issue with a message (an empty rejection would leave the user without a reason).
template <class F>
void accept_or_reject(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (e.issues().empty() || e.issues().front().message.empty()) __builtin_trap();
    if (std::string_view(e.what()).empty()) __builtin_trap();
  }
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace quakerail::fuzz
