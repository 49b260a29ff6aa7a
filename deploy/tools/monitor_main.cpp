// mact_monitor: watch a training cluster from any machine on its DDS domain
// (deploy/tools/monitor.h).
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "common/dds/profiles.h"
#include "common/util/config_error.h"
#include "deploy/tools/monitor.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mact_monitor: reads mact/learner_stats, mact/actor_stats, mact/beta and mact/episodes and prints a\n"
               "live table (per actor: alive or silent, env steps/s, policy version, lag; the learner: updates/s,\n"
               "losses, beta, buffer, drops; the discriminator: beta, energy, M, its steps against those due).\n"
               "With --png, writes the training success curve when it stops."};
  std::uint32_t domain = 0;
  std::string prefix = "mact/";
  double period = 2.0;
  double seconds = 0.0;
  std::string png;
  bool line = false;
  app.add_option("--domain", domain, "DDS domain id")->capture_default_str();
  app.add_option("--prefix", prefix, "topic prefix")->capture_default_str();
  app.add_option("--period", period, "seconds between tables")->capture_default_str();
  app.add_option("--seconds", seconds, "stop after this long (0: at Ctrl-C)")->capture_default_str();
  app.add_option("--png", png, "on exit: the success curve as this PNG (and <png>.csv), via gnuplot");
  app.add_flag("--line", line, "one progress line per period instead of the table");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!(period > 0)) throw mact::common::ConfigError("--period must be > 0");
    mact::common::dds::load_profiles(mact::common::dds::default_profiles_path());
    mact::launch::Monitor monitor(domain, prefix);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    while (!g_stop.load()) {
      monitor.poll();
      const auto now = std::chrono::steady_clock::now();
      if (now >= next) {
        std::cout << (line ? monitor.state().progress_line(now) + "\n" : monitor.state().table(now) + "\n")
                  << std::flush;
        next = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(period));
      }
      if (seconds > 0 && now - start >= std::chrono::duration<double>(seconds)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    monitor.poll();
    if (!png.empty() && monitor.state().episodes() == 0) {
      std::cerr << "mact_monitor: no training episode seen on domain " << domain << ": no curve written" << std::endl;
      return 1;
    }
    if (!png.empty()) {
      const std::string csv = png + ".csv";
      monitor.state().write_curve_csv(csv);
      const std::string command =
          "gnuplot -e \"set terminal pngcairo size 800,500; set output '" + png +
          "'; set datafile separator ','; set key autotitle columnhead; set title 'training success (mact/episodes, "
          "20-episode buckets)'; set xlabel 'env steps (all actors)'; set ylabel 'success rate'; set yrange [0:1]; "
          "plot '" + csv + "' using 1:2 with linespoints title 'success'\"";
      if (std::system(command.c_str()) != 0) {
        std::cerr << "mact_monitor: gnuplot failed; the curve is in " << csv << std::endl;
        return 1;
      }
      std::cout << "wrote " << png << " (" << monitor.state().episodes() << " episodes)" << std::endl;
    }
  } catch (const mact::common::ConfigError& e) {
    std::cerr << "mact_monitor: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mact_monitor: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
