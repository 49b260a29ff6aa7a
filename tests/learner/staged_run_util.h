#pragma once
/// What the staged-training run tests (SAC/MACT and PPO) share: reading the
/// files a run writes, its curve without the clock column, and the tiny
/// scenario both train on.
#include <cstddef>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace mact::learner::testing {

inline std::string file_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

inline std::vector<std::string> lines_of(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(file_text(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::string last_field(const std::string& line) { return line.substr(line.rfind(',') + 1); }

/// A curve's rows without wall_seconds (the only column that depends on the clock).
inline std::vector<std::string> without_wall_seconds(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    const std::size_t first = line.find(',');
    const std::size_t second = line.find(',', first + 1);
    out.push_back(line.substr(0, first) + line.substr(second));
  }
  return out;
}

/// Writes a scenario overlay at `path`: the 5-agent scenario with 2 agents,
/// no cylinders and 200-step episodes.
inline void write_two_agent_scenario(const std::string& path) {
  std::ofstream(path) << "base: deploy/configs/scenario_5.yaml\n"
                         "arena:\n  obstacles: []\nagents:\n  num_agents: 2\nepisode:\n  max_steps: 200\n";
}

}  // namespace mact::learner::testing
