// The case's `outputs` map -> Case::outputs (private to quakerail::io).
#pragma once

#include <vector>

#include "quakerail/io/case_file.hpp"

namespace quakerail::io {

/// Reads the validated `outputs` view into c.outputs; problems the schema cannot see (a group
/// name that does not exist, an empty group list) are appended to `issues`, each naming the
/// file:line of the offending list element, the key and the allowed values.
void read_outputs(const Document& doc, const View& outputs, Case& c, std::vector<InputIssue>& issues);

}  // namespace quakerail::io
