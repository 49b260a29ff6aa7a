#include "actor/evaluation_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::actor {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A CSV field: quoted (quotes doubled) when it holds a comma, quote or newline.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// The first 12 hex digits of a SHA-256 (enough to tell files apart in a table).
constexpr std::size_t kShortHash = 12;

// "path (sha256 0123456789ab)", or "-" for a controller without a file.
std::string file_cell(const std::string& file, const std::string& sha256) {
  if (file.empty()) return "-";
  return file + " (sha256 " + sha256.substr(0, kShortHash) + ")";
}

std::string pad(const std::string& text, std::size_t width, bool left = false) {
  if (text.size() >= width) return text;
  const std::string fill(width - text.size(), ' ');
  return left ? text + fill : fill + text;
}

std::string common_note(std::span<const ReportRow> rows) {
  std::ostringstream out;
  out << "Extra distance, extra steps, path length and time to goal are means over the episodes "
         "that EVERY compared policy solved on that scenario (common episodes:";
  std::string last;
  for (const ReportRow& row : rows) {
    if (row.scenario == last) continue;
    last = row.scenario;
    out << " " << row.scenario << " " << row.common_episodes << "/" << row.episodes;
  }
  out << "); success, danger-state rate and collisions are over all episodes.";
  return out.str();
}

}  // namespace

std::vector<std::size_t> common_solved_episodes(std::span<const common::EvaluationResult* const> results) {
  std::vector<std::size_t> common;
  if (results.empty()) return common;
  const common::EvaluationResult& first = *results.front();
  for (const common::EvaluationResult* r : results) {
    MACT_CHECK(r->seeds == first.seeds && r->episodes.size() == first.seeds.size())
        << "results must share one seed list";
  }
  for (std::size_t e = 0; e < first.seeds.size(); ++e) {
    bool all = true;
    for (const common::EvaluationResult* r : results) all = all && r->episodes[e].success;
    if (all) common.push_back(e);
  }
  return common;
}

std::vector<ReportRow> build_report(std::span<const ScenarioEvaluation> evaluations) {
  std::vector<ReportRow> rows;
  for (const ScenarioEvaluation& scenario : evaluations) {
    std::vector<const common::EvaluationResult*> results;
    for (const PolicyEvaluation& p : scenario.policies) results.push_back(&p.result);
    const std::vector<std::size_t> common = common_solved_episodes(results);
    for (const PolicyEvaluation& p : scenario.policies) {
      ReportRow row;
      row.scenario = scenario.scenario;
      row.policy = p.policy;
      row.num_agents = scenario.num_agents;
      const common::EvaluationSummary all = common::summarize(p.result.episodes);
      row.episodes = all.episodes;
      row.success_rate = all.success_rate;
      row.danger_rate = all.danger_rate;
      row.danger_rate_agents = all.danger_rate_agents;
      row.danger_rate_obstacles = all.danger_rate_obstacles;
      row.danger_rate_walls = all.danger_rate_walls;
      row.not_arrived = all.not_arrived;
      row.near_misses = all.near_misses;
      row.filtered_rate = all.filtered_rate;
      row.collisions = all.collisions;
      row.common_episodes = static_cast<int>(common.size());
      row.wall_seconds = p.wall_seconds;
      row.policy_file = p.policy_file;
      row.policy_sha256 = p.policy_sha256;
      if (common.empty()) {
        row.extra_distance = row.extra_steps = row.path_length = row.last_arrival_time = kNaN;
      } else {
        std::vector<common::EpisodeMetrics> solved;
        solved.reserve(common.size());
        for (std::size_t e : common) solved.push_back(p.result.episodes[e]);
        const common::EvaluationSummary s = common::summarize(solved);
        row.extra_distance = s.extra_distance;
        row.extra_steps = s.extra_steps;
        row.path_length = s.path_length;
        row.last_arrival_time = s.last_arrival_time;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

std::string format_table(std::span<const ReportRow> rows) {
  std::ostringstream out;
  out << pad("scenario", 14, true) << pad("policy", 12, true) << pad("N", 4) << pad("episodes", 9)
      << pad("success", 9) << pad("danger", 9) << pad("collis.", 9) << pad("common", 8)
      << pad("extra_m", 9) << pad("extra_st", 9) << pad("path_m", 8) << pad("t_last_s", 9)
      << pad("wall_s", 8) << "\n";
  for (const ReportRow& r : rows) {
    out << pad(r.scenario, 14, true) << pad(r.policy, 12, true) << pad(std::to_string(r.num_agents), 4)
        << pad(std::to_string(r.episodes), 9) << pad(fixed(r.success_rate, 3), 9)
        << pad(fixed(r.danger_rate, 4), 9) << pad(fixed(r.collisions, 2), 9)
        << pad(std::to_string(r.common_episodes), 8) << pad(fixed(r.extra_distance, 3), 9)
        << pad(fixed(r.extra_steps, 1), 9) << pad(fixed(r.path_length, 3), 8)
        << pad(fixed(r.last_arrival_time, 2), 9) << pad(fixed(r.wall_seconds, 1), 8) << "\n";
  }
  out << common_note(rows) << "\n";
  std::vector<std::string> listed;
  for (const ReportRow& r : rows) {
    if (r.policy_file.empty()) continue;
    const std::string line = "policy " + r.policy + ": " + r.policy_file + " sha256 " + r.policy_sha256;
    bool seen = false;
    for (const std::string& l : listed) seen = seen || l == line;
    if (seen) continue;
    listed.push_back(line);
    out << line << "\n";
  }
  return out.str();
}

std::string format_markdown(std::span<const ReportRow> rows) {
  std::ostringstream out;
  out << "| scenario | policy | N | episodes | success | danger-state rate | collisions / episode | "
         "common episodes | extra distance (m) | extra steps | path length (m) | time to goal, last "
         "agent (s) | danger with agents / obstacles / walls | not arrived / episode (within "
      << fixed(common::kNearMissDistance * 100.0, 0)
      << " cm) | actions changed by the safety filter | policy file (sha256) |\n";
  out << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const ReportRow& r : rows) {
    out << "| " << r.scenario << " | " << r.policy << " | " << r.num_agents << " | " << r.episodes
        << " | " << fixed(r.success_rate, 3) << " | " << fixed(r.danger_rate, 4) << " | "
        << fixed(r.collisions, 2) << " | " << r.common_episodes << " | "
        << fixed(r.extra_distance, 3) << " | " << fixed(r.extra_steps, 1) << " | "
        << fixed(r.path_length, 3) << " | " << fixed(r.last_arrival_time, 2) << " | "
        << fixed(r.danger_rate_agents, 4) << " / " << fixed(r.danger_rate_obstacles, 4) << " / "
        << fixed(r.danger_rate_walls, 4) << " | " << fixed(r.not_arrived, 2) << " ("
        << fixed(r.near_misses, 2) << ") | " << fixed(r.filtered_rate, 4) << " | "
        << file_cell(r.policy_file, r.policy_sha256) << " |\n";
  }
  out << "\n" << common_note(rows) << "\n";
  return out.str();
}

std::string method_of(const std::string& policy) {
  const std::size_t at = policy.rfind("_s");
  if (at == std::string::npos || at == 0 || at + 2 == policy.size()) return policy;
  for (std::size_t i = at + 2; i < policy.size(); ++i) {
    if (policy[i] < '0' || policy[i] > '9') return policy;
  }
  return policy.substr(0, at);
}

std::vector<MethodRow> build_method_table(std::span<const ReportRow> rows) {
  std::vector<MethodRow> methods;
  // Running sums; the means are taken once every row is in.
  const auto add = [](SeedSpread& spread, double value, bool first) {
    spread.mean += value;
    spread.min = first ? value : std::min(spread.min, value);
    spread.max = first ? value : std::max(spread.max, value);
  };
  for (const ReportRow& row : rows) {
    const std::string method = method_of(row.policy);
    MethodRow* group = nullptr;
    for (MethodRow& m : methods) {
      if (m.scenario == row.scenario && m.method == method) group = &m;
    }
    if (!group) {
      methods.push_back(MethodRow{});
      group = &methods.back();
      group->scenario = row.scenario;
      group->method = method;
      group->num_agents = row.num_agents;
    }
    MACT_CHECK(group->num_agents == row.num_agents)
        << row.scenario << "/" << row.policy << ": " << row.num_agents << " agents, its method "
        << group->num_agents;
    const bool first = group->seeds == 0;
    ++group->seeds;
    add(group->success_rate, row.success_rate, first);
    add(group->danger_rate, row.danger_rate, first);
    add(group->danger_rate_agents, row.danger_rate_agents, first);
    add(group->danger_rate_obstacles, row.danger_rate_obstacles, first);
    add(group->collisions, row.collisions, first);
    add(group->not_arrived, row.not_arrived, first);
    add(group->near_misses, row.near_misses, first);
    group->common_episodes = row.common_episodes;
    group->policies.push_back(row.policy);
    group->policy_sha256.push_back(row.policy_sha256);
    add(group->extra_distance, row.common_episodes > 0 ? row.extra_distance : 0.0, first);
    add(group->extra_steps, row.common_episodes > 0 ? row.extra_steps : 0.0, first);
  }
  for (MethodRow& m : methods) {
    for (SeedSpread* spread :
         {&m.success_rate, &m.danger_rate, &m.danger_rate_agents, &m.danger_rate_obstacles,
          &m.collisions, &m.not_arrived, &m.near_misses, &m.extra_distance, &m.extra_steps}) {
      spread->mean /= m.seeds;
    }
  }
  return methods;
}

std::string format_method_markdown(std::span<const MethodRow> rows) {
  const auto format = [](const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return std::string(buffer);
  };
  // "mean" or "mean (min..max)", each `pattern` of `scale` * value.
  const auto cell = [&](const SeedSpread& spread, int seeds, double scale, const char* pattern) {
    std::string text = format(pattern, scale * spread.mean);
    if (seeds > 1) {
      text += " (" + format(pattern, scale * spread.min) + ".." + format(pattern, scale * spread.max) + ")";
    }
    return text;
  };
  std::ostringstream out;
  out << "| agents | method | seeds | success | danger-state rate | danger with agents / obstacles | "
         "collisions / episode | not arrived / episode (within "
      << fixed(common::kNearMissDistance * 100.0, 0)
      << " cm) | extra distance (m) | extra steps | common episodes | policy files (sha256) |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodRow& m : rows) {
    const bool solved = m.common_episodes > 0;
    out << "| " << m.num_agents << " | " << m.method << " | " << m.seeds << " | "
        << cell(m.success_rate, m.seeds, 100.0, "%.0f%%") << " | "
        << cell(m.danger_rate, m.seeds, 100.0, "%.2f%%") << " | "
        << format("%.2f%%", 100.0 * m.danger_rate_agents.mean) << " / "
        << format("%.2f%%", 100.0 * m.danger_rate_obstacles.mean) << " | "
        << cell(m.collisions, m.seeds, 1.0, "%.1f") << " | " << format("%.2f", m.not_arrived.mean)
        << " (" << format("%.2f", m.near_misses.mean) << ") | "
        << (solved ? cell(m.extra_distance, m.seeds, 1.0, "%.3f") : "n/a") << " | "
        << (solved ? format("%.1f", m.extra_steps.mean) : "n/a") << " | " << m.common_episodes
        << " | ";
    std::string files;
    for (std::size_t i = 0; i < m.policies.size(); ++i) {
      if (m.policy_sha256[i].empty()) continue;
      files += (files.empty() ? "" : ", ") + m.policies[i] + " " + m.policy_sha256[i].substr(0, kShortHash);
    }
    out << (files.empty() ? "-" : files) << " |\n";
  }
  return out.str();
}

std::string format_csv(std::span<const ReportRow> rows) {
  std::ostringstream out;
  out << "scenario,policy,num_agents,episodes,success_rate,danger_rate,collisions,common_episodes,"
         "extra_distance,extra_steps,path_length,last_arrival_time,wall_seconds,"
         "danger_rate_agents,danger_rate_obstacles,danger_rate_walls,not_arrived,near_misses,"
         "filtered_rate,policy_file,policy_sha256\n";
  for (const ReportRow& r : rows) {
    out << r.scenario << ',' << r.policy << ',' << r.num_agents << ',' << r.episodes << ','
        << json_number(r.success_rate) << ',' << json_number(r.danger_rate) << ','
        << json_number(r.collisions) << ',' << r.common_episodes << ','
        << (std::isfinite(r.extra_distance) ? json_number(r.extra_distance) : "") << ','
        << (std::isfinite(r.extra_steps) ? json_number(r.extra_steps) : "") << ','
        << (std::isfinite(r.path_length) ? json_number(r.path_length) : "") << ','
        << (std::isfinite(r.last_arrival_time) ? json_number(r.last_arrival_time) : "") << ','
        << json_number(r.wall_seconds) << ',' << json_number(r.danger_rate_agents) << ','
        << json_number(r.danger_rate_obstacles) << ',' << json_number(r.danger_rate_walls) << ','
        << json_number(r.not_arrived) << ',' << json_number(r.near_misses) << ','
        << json_number(r.filtered_rate) << ',' << csv_field(r.policy_file) << ',' << r.policy_sha256 << '\n';
  }
  return out.str();
}

std::string format_json(std::span<const ReportRow> rows) {
  std::ostringstream out;
  out << "{\n  \"note\": " << json_string(common_note(rows)) << ",\n  \"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& r = rows[i];
    out << "    {\"scenario\": " << json_string(r.scenario) << ", \"policy\": " << json_string(r.policy)
        << ", \"num_agents\": " << r.num_agents << ", \"episodes\": " << r.episodes
        << ", \"success_rate\": " << json_number(r.success_rate)
        << ", \"danger_rate\": " << json_number(r.danger_rate)
        << ", \"danger_rate_agents\": " << json_number(r.danger_rate_agents)
        << ", \"danger_rate_obstacles\": " << json_number(r.danger_rate_obstacles)
        << ", \"danger_rate_walls\": " << json_number(r.danger_rate_walls)
        << ", \"not_arrived\": " << json_number(r.not_arrived)
        << ", \"near_misses\": " << json_number(r.near_misses)
        << ", \"filtered_rate\": " << json_number(r.filtered_rate)
        << ", \"collisions\": " << json_number(r.collisions)
        << ", \"common_episodes\": " << r.common_episodes
        << ", \"extra_distance\": " << json_number(r.extra_distance)
        << ", \"extra_steps\": " << json_number(r.extra_steps)
        << ", \"path_length\": " << json_number(r.path_length)
        << ", \"last_arrival_time\": " << json_number(r.last_arrival_time)
        << ", \"wall_seconds\": " << json_number(r.wall_seconds)
        << ", \"policy_file\": " << (r.policy_file.empty() ? "null" : json_string(r.policy_file))
        << ", \"policy_sha256\": " << (r.policy_sha256.empty() ? "null" : json_string(r.policy_sha256))
        << "}"
        << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
  return out.str();
}

std::string format_episodes_csv(std::span<const ScenarioEvaluation> evaluations) {
  std::ostringstream out;
  out << "scenario,policy,seed,success,steps,arrived,collisions,danger_rate,mean_path_length,"
         "mean_extra_distance,mean_extra_steps,mean_return,last_arrival_time,danger_rate_agents,"
         "danger_rate_obstacles,danger_rate_walls,near_misses,filtered_steps\n";
  for (const ScenarioEvaluation& s : evaluations) {
    for (const PolicyEvaluation& p : s.policies) {
      for (std::size_t e = 0; e < p.result.episodes.size(); ++e) {
        const common::EpisodeMetrics& m = p.result.episodes[e];
        out << s.scenario << ',' << p.policy << ',' << p.result.seeds[e] << ',' << (m.success ? 1 : 0)
            << ',' << m.steps << ',' << m.num_arrived << ',' << m.collisions << ','
            << json_number(m.danger_rate) << ',' << json_number(m.mean_path_length) << ','
            << json_number(m.mean_extra_distance) << ',' << json_number(m.mean_extra_steps) << ','
            << json_number(m.mean_return) << ',' << json_number(m.last_arrival_time) << ','
            << json_number(m.danger_rate_agents) << ',' << json_number(m.danger_rate_obstacles) << ','
            << json_number(m.danger_rate_walls) << ',' << common::near_misses(m) << ','
            << m.filtered_steps << '\n';
      }
    }
  }
  return out.str();
}

std::string format_trajectory_csv(const common::Trajectory& trajectory) {
  std::ostringstream out;
  out << "step";
  for (int i = 0; i < trajectory.num_agents; ++i) out << ",x" << i << ",y" << i;
  out << "\n";
  const std::size_t n = static_cast<std::size_t>(trajectory.num_agents);
  const std::size_t steps = n == 0 ? 0 : trajectory.x.size() / n;
  for (std::size_t t = 0; t < steps; ++t) {
    out << t;
    for (std::size_t i = 0; i < n; ++i) {
      out << ',' << json_number(trajectory.x[t * n + i]) << ',' << json_number(trajectory.y[t * n + i]);
    }
    out << "\n";
  }
  return out.str();
}

TrajectoryLayout trajectory_layout(std::size_t panels) {
  MACT_CHECK(panels > 0) << "a trajectory figure needs a panel";
  TrajectoryLayout layout;
  layout.columns = static_cast<int>(std::min<std::size_t>(panels, kTrajectoryMaxColumns));
  const std::size_t columns = static_cast<std::size_t>(layout.columns);
  layout.rows = static_cast<int>((panels + columns - 1) / columns);
  layout.width = layout.columns * kTrajectoryPanelWidth;
  layout.height = layout.rows * kTrajectoryPanelHeight;
  return layout;
}

std::string format_gnuplot_script(const TrajectoryPlot& plot) {
  const std::size_t panels = plot.policy_names.size();
  MACT_CHECK(panels == plot.csv_paths.size() && panels > 0) << "one CSV per policy";
  const TrajectoryLayout layout = trajectory_layout(panels);
  std::ostringstream out;
  const double h = plot.half_size;
  out << "set terminal pngcairo size " << layout.width << "," << layout.height
      << " noenhanced font 'sans,10'\n";
  out << "set output '" << plot.png_path << "'\n";
  out << "set datafile separator ','\n";
  out << "set size ratio -1\nunset key\n";
  out << "set xrange [" << -h << ":" << h << "]\nset yrange [" << -h << ":" << h << "]\n";
  out << "set multiplot layout " << layout.rows << "," << layout.columns << " rowsfirst title '"
      << plot.title << "' font 'sans,13'\n";
  for (std::size_t p = 0; p < panels; ++p) {
    out << "unset object\n";
    int object = 1;
    for (const common::Obstacle& o : plot.obstacles) {
      out << "set object " << object++ << " circle at " << o.x << "," << o.y << " size " << o.radius
          << " fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'\n";
    }
    for (const common::Vec2& g : plot.goals) {
      // Goals as the arrival circles (0.03 m) drawn hollow.
      out << "set object " << object++ << " circle at " << g.x << "," << g.y
          << " size 0.03 fs empty border lc rgb 'black'\n";
    }
    out << "set title '" << plot.policy_names[p] << "'\n";
    out << "plot for [i=0:" << plot.num_agents - 1 << "] '" << plot.csv_paths[p]
        << "' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1)";
    out << ", '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'\n";
    for (const common::Vec2& s : plot.starts) out << s.x << "," << s.y << "\n";
    out << "e\n";
  }
  out << "unset multiplot\n";
  return out.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream file(path);
  if (!file) throw common::ConfigError(path + ": cannot open for writing");
  file << text;
  if (!file) throw common::ConfigError(path + ": write failed");
}

}  // namespace mact::actor
