// The case's `outputs` map -> Case::outputs (private to quakerail::io).
#pragma once

#include <vector>

#include "quakerail/io/case_file.hpp"

namespace quakerail::io {

/// Reads the validated `outputs` map of `root` into c.outputs (and its rate into c.run);
/// problems the schema cannot see (a group name that does not exist or is listed twice, an
/// empty group list, a rate longer than the run) are appended to `issues`, each
/// naming the file:line of the offending value, the key and the allowed values.
void read_outputs(const Document& doc, const View& root, Case& c, std::vector<InputIssue>& issues);

}  // namespace quakerail::io
