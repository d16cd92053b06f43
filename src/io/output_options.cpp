// The case's `outputs` map: which channel groups a run writes and where the derived channels
// are measured.
#include "output_options.hpp"

#include <algorithm>

namespace quakerail::io {

void read_outputs(const Document& doc, const View& root, Case& c, std::vector<InputIssue>& issues) {
  const View outputs = root.map("outputs");
  OutputOptions& o = c.outputs;
  o.floor_height_m = outputs.number("floor_height_m");
  const std::string format = outputs.string("format");
  o.csv = format != "hdf5";
  o.hdf5 = format != "csv";

  // Output rate: outputs.dt_s, when given, replaces time.output_dt_s.
  if (outputs.has("dt_s")) {
    const double dt = outputs.number("dt_s");
    if (dt > c.run.t_end_s - c.run.t_start_s)
      issues.push_back(outputs.issue("dt_s", "the output interval (" + std::to_string(dt) + " s) exceeds the run (time.end_s = " +
                                                 std::to_string(c.run.t_end_s) + " s); make it at most the run's length"));
    else
      c.run.output_dt_s = dt;
  }

  // Channel groups: names from the fixed list, each once, at least one.
  const std::vector<std::string>& names = group_names();
  std::string allowed;
  for (const std::string& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  const std::vector<std::string> given = outputs.strings("groups");
  const YAML::Node written = outputs.has("groups") ? outputs.raw("groups") : YAML::Node();
  auto at = [&](size_t i) {
    return written.IsSequence() && i < written.size() ? doc.location(written[i]) : outputs.location("groups");
  };
  o.groups.clear();
  for (size_t i = 0; i < given.size(); ++i) {
    const auto it = std::find(names.begin(), names.end(), given[i]);
    const std::string key = outputs.path("groups") + "[" + std::to_string(i) + "]";
    if (it == names.end()) {
      issues.push_back({at(i), key, "unknown channel group '" + given[i] + "'; allowed: " + allowed});
      continue;
    }
    const auto g = static_cast<ChannelGroup>(it - names.begin());
    if (std::find(o.groups.begin(), o.groups.end(), g) != o.groups.end()) {
      issues.push_back({at(i), key, "channel group '" + given[i] + "' is listed twice"});
      continue;
    }
    o.groups.push_back(g);
  }
  if (given.empty())
    issues.push_back(outputs.issue("groups", "at least one channel group is needed; allowed: " + allowed));
  std::sort(o.groups.begin(), o.groups.end());
}

}  // namespace quakerail::io
