#include "learner/learning_curve.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "common/check.h"
#include "common/util/config_error.h"

namespace mact::learner {

CurvePoint curve_point(const common::EvaluationSummary& summary, std::int64_t env_steps,
                       double wall_seconds, std::int64_t updates) {
  CurvePoint p;
  p.env_steps = env_steps;
  p.wall_seconds = wall_seconds;
  p.updates = updates;
  p.eval_return = summary.mean_return;
  p.success_rate = summary.success_rate;
  p.danger_rate = summary.danger_rate;
  p.collisions = summary.collisions;
  p.extra_distance = summary.extra_distance;
  p.extra_steps = summary.extra_steps;
  p.arrived_share = summary.arrived_share;
  return p;
}

void TrainingEpisodeCounter::flush_into(CurvePoint& point) {
  point.train_episodes = episodes;
  point.train_success_rate = episodes > 0 ? static_cast<double>(successes) / episodes : 0.0;
  episodes = 0;
  successes = 0;
}

namespace {
constexpr const char* kCurveHeader =
    "env_steps,wall_seconds,updates,eval_return,success_rate,danger_rate,collisions,"
    "extra_distance,extra_steps,arrived_share,beta,energy,alpha,train_success_rate,"
    "train_episodes";
}  // namespace

CurveWriter::CurveWriter(const std::string& path, bool append, bool stage_column)
    : stage_column_(stage_column) {
  const bool had_rows = append && std::filesystem::exists(path) && std::filesystem::file_size(path) > 0;
  file_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!file_) throw common::ConfigError(path + ": cannot open for writing");
  if (had_rows) return;
  file_ << kCurveHeader << (stage_column_ ? ",stage\n" : "\n");
  file_.flush();
}

void CurveWriter::write_fields(const CurvePoint& p) {
  file_ << p.env_steps << ',' << p.wall_seconds << ',' << p.updates << ',' << p.eval_return << ','
        << p.success_rate << ',' << p.danger_rate << ',' << p.collisions << ',' << p.extra_distance
        << ',' << p.extra_steps << ',' << p.arrived_share << ',' << p.beta << ',' << p.energy << ','
        << p.alpha << ',' << p.train_success_rate << ',' << p.train_episodes;
}

void CurveWriter::write(const CurvePoint& p) {
  MACT_CHECK(!stage_column_) << "CurveWriter: a row of a staged curve needs its stage";
  write_fields(p);
  file_ << '\n';
  file_.flush();
}

void CurveWriter::write(const CurvePoint& p, const std::string& stage) {
  MACT_CHECK(stage_column_) << "CurveWriter: this curve has no stage column";
  write_fields(p);
  file_ << ',' << stage << '\n';
  file_.flush();
}

std::vector<CurvePoint> read_curve(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw common::ConfigError(path + ": cannot open the learning curve");
  std::string line;
  if (!std::getline(file, line)) throw common::ConfigError(path + ": empty learning curve (no header)");
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream in(text);
    std::string field;
    while (std::getline(in, field, ',')) fields.push_back(field);
    return fields;
  };
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw common::ConfigError(path + ": no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  struct Field {
    std::size_t column;
    double* value;
  };
  std::vector<CurvePoint> points;
  int row = 1;
  while (std::getline(file, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    CurvePoint p;
    double env_steps = 0;
    double updates = 0;
    const Field columns[] = {
        {column("env_steps"), &env_steps},       {column("wall_seconds"), &p.wall_seconds},
        {column("updates"), &updates},           {column("eval_return"), &p.eval_return},
        {column("success_rate"), &p.success_rate}, {column("danger_rate"), &p.danger_rate},
        {column("collisions"), &p.collisions},   {column("extra_distance"), &p.extra_distance},
        {column("extra_steps"), &p.extra_steps}, {column("arrived_share"), &p.arrived_share},
        {column("beta"), &p.beta},               {column("energy"), &p.energy},
        {column("alpha"), &p.alpha},             {column("train_success_rate"), &p.train_success_rate},
        {column("train_episodes"), &p.train_episodes}};
    for (const Field& f : columns) {
      if (f.column >= fields.size()) {
        throw common::ConfigError(path + ": row " + std::to_string(row) + " has " +
                                  std::to_string(fields.size()) + " fields");
      }
      try {
        std::size_t used = 0;
        *f.value = std::stod(fields[f.column], &used);
        if (used != fields[f.column].size()) throw std::invalid_argument("trailing text");
      } catch (const std::exception&) {
        throw common::ConfigError(path + ": row " + std::to_string(row) + ", column " + header[f.column] +
                                  " = '" + fields[f.column] + "': not a number");
      }
    }
    p.env_steps = static_cast<std::int64_t>(std::llround(env_steps));
    p.updates = static_cast<std::int64_t>(std::llround(updates));
    points.push_back(p);
  }
  return points;
}

void log_evaluation(const CurvePoint& p, double eval_seconds, const std::string& extra) {
  spdlog::info("eval @ {} env steps ({:.0f} s, eval {:.1f} s): success {:.0f}%  arrived {:.0f}%  "
               "danger {:.2f}%  return {:.2f}  {}",
               p.env_steps, p.wall_seconds, eval_seconds, 100 * p.success_rate,
               100 * p.arrived_share, 100 * p.danger_rate, p.eval_return, extra);
}

}  // namespace mact::learner
