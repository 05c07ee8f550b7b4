// `quadpart partition MESH... --pipeline NAME --out DIR [--jobs N]` with several meshes:
// one worker process per mesh (this program again, on one mesh), at most N at once,
// each writing DIR/<stem>/ (name-2, name-3, ... where stems collide, in argument order)
// with its stdout and stderr in DIR/<stem>/log.txt; then DIR/summary.csv and
// DIR/summary.json, one row per mesh in argument order (doc/command_line.md,
// "Collections"). Worker processes keep one failure (even a crash) from stopping the
// others, and every mesh's outputs are those of a one-mesh run whatever N is.
#include "cli.h"
#include "cli_common.h"
#include "progress_line.h"

#include <quadpart/exceptions.h>
#include <quadpart/io/internal/atomic_file.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace cli {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

struct Row {
  std::string mesh, folder;
  int exit_status = -1;  //!< -1 while not finished
  double seconds = 0;
  ordered_json report;   //!< the worker's report.json, when it wrote one
  std::string log;       //!< its stdout and stderr
  pid_t pid = -1;
  std::chrono::steady_clock::time_point start;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

//! The last non-empty line of the log that names an error, for the summaries.
std::string error_line(const Row& r) {
  if (r.exit_status == 0) return {};
  std::istringstream in(r.log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("quadpart:", 0) == 0) last = line;
  if (last.empty() && r.exit_status == 1 && !r.report.is_null()) return "the layout is not valid";
  return last;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string number(double x) {
  std::ostringstream s;
  s << std::setprecision(std::numeric_limits<double>::max_digits10) << x;
  return s.str();
}

//! The figures of a row that come from report.json (null when it has none).
struct Figures {
  ordered_json faces, patches, global_cost, coverage, fit_deviation;
};

Figures figures(const Row& r) {
  Figures f{nullptr, nullptr, nullptr, nullptr, nullptr};
  const ordered_json& j = r.report;
  if (!j.is_object()) return f;
  if (j.contains("input") && j["input"].contains("faces")) f.faces = j["input"]["faces"];
  if (j.contains("patches")) f.patches = j["patches"];
  if (j.contains("global_cost")) f.global_cost = j["global_cost"];
  if (j.contains("feature_edges")) {
    const double total = j["feature_edges"].value("total", 0.0), on = j["feature_edges"].value("on_boundary", 0.0);
    f.coverage = total > 0 ? on / total : 1.0;  // as report.json's feature_edges (1 when there is none)
  }
  if (j.contains("fit") && j["fit"].contains("max")) f.fit_deviation = j["fit"]["max"];
  return f;
}

std::string csv_value(const ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) return number(v.get<double>());
  if (v.is_number()) return v.dump();
  return csv_field(v.is_string() ? v.get<std::string>() : v.dump());
}

} // namespace

std::vector<std::string> collection_folders(const std::vector<std::string>& meshes) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const std::string& m : meshes) {
    std::string stem = fs::path(m).stem().string();
    if (stem.empty() || stem == "." || stem == "..") stem = "mesh";
    std::string name = stem;
    for (int k = 2; used.count(name); ++k) name = stem + "-" + std::to_string(k);
    used.insert(name);
    out.push_back(name);
  }
  return out;
}

int run_collection_command(const std::vector<std::string>& meshes, const std::string& pipeline,
                           const std::vector<std::string>& sets, bool fit, const std::string& dir, int jobs,
                           bool ascii) {
  if (jobs < 1) throw quadpart::Invalid_parameter("--jobs must be at least 1");
  validate_partition_arguments(pipeline, sets, fit);  // exit 2 before any work
  make_directory(dir);
  // The worker is this program: /proc/self/exe on Linux.
  std::error_code ec;
  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec || exe.empty()) throw quadpart::Error("cannot find this program's own path (/proc/self/exe)");

  const std::vector<std::string> folders = collection_folders(meshes);
  std::vector<Row> rows(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    rows[i].mesh = meshes[i];
    rows[i].folder = folders[i];
  }
  Progress_line progress;
  std::size_t next = 0, running = 0, done = 0, printed = 0;

  auto spawn = [&](Row& r) {
    const std::string sub = dir + "/" + r.folder;
    make_directory(sub);
    fs::remove(sub + "/report.json", ec);  // never read a previous run's report
    std::vector<std::string> args = {exe, "partition", r.mesh, "--pipeline", pipeline};
    for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
    if (fit) args.push_back("--fit");
    if (ascii) args.push_back("--ascii");
    args.insert(args.end(), {"--out", sub});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    const std::string log = sub + "/log.txt";
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&fa, STDIN_FILENO);
    r.start = std::chrono::steady_clock::now();
    const int e = posix_spawn(&r.pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (e != 0) {
      r.pid = -1;
      r.exit_status = 1;
      r.log = "quadpart: internal error: cannot start a worker process: " + std::string(std::strerror(e)) + "\n";
      ++done;
    } else {
      ++running;
    }
  };
  auto finish = [&](Row& r, int status) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
    const std::string sub = dir + "/" + r.folder;
    r.log = read_text(sub + "/log.txt");
    if (WIFEXITED(status)) {
      r.exit_status = WEXITSTATUS(status);
      if (r.exit_status != 0 && r.exit_status != 1 && r.exit_status != 2) r.exit_status = 1;
    } else {
      r.exit_status = 1;
      r.log += "quadpart: internal error: the worker was killed by signal " +
               std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0) + "\n";
    }
    if (fs::exists(sub + "/report.json")) {
      try {
        r.report = ordered_json::parse(read_text(sub + "/report.json"));
      } catch (const std::exception&) {
        r.report = nullptr;
      }
    }
    --running;
    ++done;
  };
  auto print_finished = [&]() {
    // Worker output in argument order, whatever order the workers end in.
    while (printed < rows.size() && rows[printed].exit_status >= 0) {
      const Row& r = rows[printed++];
      progress.clear();
      (r.exit_status == 0 ? std::cout : std::cerr) << r.log << std::flush;
    }
    if (done < rows.size())
      progress.show("quadpart: " + std::to_string(done) + "/" + std::to_string(rows.size()) + " meshes done, " +
                    std::to_string(running) + " running");
  };

  while (done < rows.size()) {
    while (running < static_cast<std::size_t>(jobs) && next < rows.size()) spawn(rows[next++]);
    print_finished();
    if (running == 0) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw quadpart::Error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    for (Row& r : rows)
      if (r.pid == pid && r.exit_status < 0) finish(r, status);
  }
  print_finished();
  progress.clear();

  // The summaries, in argument order.
  int rc = 0;
  std::size_t succeeded = 0;
  for (const Row& r : rows) {
    if (r.exit_status == 0) ++succeeded;
    if (r.exit_status == 1) rc = 1;
    if (r.exit_status == 2 && rc == 0) rc = 2;
  }
  quadpart::internal::write_file_atomically(dir + "/summary.csv", [&](std::ostream& out) {
    out << "mesh,pipeline,faces,patches,G_W,coverage,fit_deviation,time_s,exit_status,folder,error\n";
    for (const Row& r : rows) {
      const Figures f = figures(r);
      out << csv_field(r.mesh) << ',' << pipeline << ',' << csv_value(f.faces) << ',' << csv_value(f.patches) << ','
          << csv_value(f.global_cost) << ',' << csv_value(f.coverage) << ',' << csv_value(f.fit_deviation) << ','
          << std::fixed << std::setprecision(3) << r.seconds << std::defaultfloat << ',' << r.exit_status << ',' << csv_field(r.folder) << ','
          << csv_field(error_line(r)) << '\n';
    }
  });
  ordered_json list = ordered_json::array();
  for (const Row& r : rows) {
    const Figures f = figures(r);
    const std::string err = error_line(r);
    list.push_back({{"mesh", r.mesh},
                    {"folder", r.folder},
                    {"faces", f.faces},
                    {"patches", f.patches},
                    {"global_cost", f.global_cost},
                    {"coverage", f.coverage},
                    {"fit_deviation", f.fit_deviation},
                    {"time_s", r.seconds},
                    {"exit_status", r.exit_status},
                    {"error", err.empty() ? ordered_json() : ordered_json(err)}});
  }
  ordered_json summary;
  summary["schema_version"] = 1;
  summary["pipeline"] = pipeline;
  summary["meshes"] = list;
  summary["succeeded"] = succeeded;
  summary["failed"] = rows.size() - succeeded;
  summary["exit_status"] = rc;
  write_json(dir + "/summary.json", summary);
  std::cout << "quadpart: " << succeeded << " of " << rows.size() << " meshes partitioned with pipeline " << pipeline
            << "; wrote " << dir << "/{summary.csv,summary.json} and one folder per mesh\n";
  return rc;
}

} // namespace cli
