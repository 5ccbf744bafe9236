#include "app/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report.hpp"
#include "app/runner.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/results_file.hpp"

extern char** environ;

namespace hstsim::app {
namespace fs = std::filesystem;

namespace {

struct Override {
  std::string key, value;  // a --set "key=value"
};
struct Variant {
  std::vector<Override> overrides;  // the study's `set`, then the variant's own
  io::Mark mark;                    // where the variant is written (its matrix values / list entry)
  std::string where;                // key path of that place, for errors
};
[[noreturn]] void fail(const io::Mark& m, const std::string& path, const std::string& what);

// A line run split into chainage pieces (study.split): piece i owns the km bins from cut[i] to
// cut[i + 1] of the lead car's path; it starts run_in earlier (from the cars' static state) and
// runs until its rear car has left its last km.
struct Split {
  int pieces = 0;
  double run_in = 0;        // m
  std::vector<double> cut;  // m, pieces + 1 chainages of the lead car (km-aligned inside)
};
struct Study {
  std::string name;
  fs::path case_file;
  std::vector<Variant> variants;
  std::vector<std::string> summary;  // JSON pointers into each variant's report
  std::optional<Split> split;
};

std::string exact(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// The pieces of study.split from the case (a multibody train at its prescribed speed): each
// piece's start is shifted from the case's by a whole number of segments, so that its output
// rows, integrator steps and segment restarts fall at the same chainages as the unsplit run's.
std::vector<Variant> splitVariants(const fs::path& case_file, const std::vector<Override>& common, Split& sp, const io::Mark& mark) {
  std::vector<std::string> args;
  for (const Override& o : common) args.push_back(o.key + "=" + o.value);
  const CaseConfig c = loadCase(case_file, args);
  if (!c.multibody_train) fail(mark, "study.split", "a split needs a case with a multibody_train (the cars' per-km statistics are what the pieces join)");
  const auto& mt = *c.multibody_train;
  const double V = mt.speed, t0 = c.simulation.start_time, dt = c.output.interval;
  const double L0 = mt.start + V * t0, L1 = L0 + V * c.simulation.duration;
  const double train = mt.car_spacing * static_cast<double>(mt.formation.size() - 1);
  sp.cut.assign(static_cast<std::size_t>(sp.pieces) + 1, 0.0);
  sp.cut.front() = L0, sp.cut.back() = L1;
  for (int i = 1; i < sp.pieces; ++i) sp.cut[static_cast<std::size_t>(i)] = 1000.0 * std::round((L0 + (L1 - L0) * i / sp.pieces) / 1000.0);
  for (int i = 0; i < sp.pieces; ++i)
    if (!(sp.cut[static_cast<std::size_t>(i) + 1] > sp.cut[static_cast<std::size_t>(i)] + sp.run_in))
      fail(mark, "study.split", "piece " + std::to_string(i + 1) + " would be shorter than its run-in: fewer pieces or a shorter run_in");
  std::vector<Variant> out;
  for (int i = 0; i < sp.pieces; ++i) {
    const double from = i == 0 ? L0 : sp.cut[static_cast<std::size_t>(i)] - sp.run_in;
    const double to = i + 1 == sp.pieces ? L1 : std::min(L1, sp.cut[static_cast<std::size_t>(i) + 1] + train);
    // Whole segments from the case's start (a segment is a whole number of output intervals and
    // macro steps): the piece's rows, steps and integrator restarts fall where the unsplit run's do.
    const double seg = c.checkpoint.segment;
    const double k = std::round((from - L0) / (V * seg));
    const double start = mt.start + V * seg * k;
    // The last piece ends where the case does (the same last row); the others a whole segment on.
    const double steps = i + 1 == sp.pieces ? std::round(c.simulation.duration / seg) - k : std::ceil((to - (start + V * t0)) / (V * seg));
    (void)dt;
    Variant v;
    v.overrides = common;
    v.overrides.push_back({"multibody_train.start", exact(start)});
    v.overrides.push_back({"simulation.duration", exact(steps * c.checkpoint.segment)});
    v.mark = mark;
    v.where = "study.split (piece " + std::to_string(i + 1) + ")";
    out.push_back(std::move(v));
  }
  return out;
}

[[noreturn]] void fail(const io::Mark& m, const std::string& path, const std::string& what) {
  throw InputError(io::formatError(m, path, what));
}

// A value as --set takes it: YAML flow text (a scalar, or a sequence of scalars).
std::string flowText(const io::ConfigNode& n, const std::string& path) {
  if (n.isScalar()) return n.quoted ? "\"" + n.text + "\"" : n.text;
  if (n.isSequence()) {
    std::string s = "[";
    for (std::size_t i = 0; i < n.children.size(); ++i) {
      if (!n.children[i].isScalar()) fail(n.children[i].mark, io::joinIndex(path, i), "expected a scalar in a sweep value");
      s += (i ? ", " : "") + flowText(n.children[i], path);
    }
    return s + "]";
  }
  fail(n.mark, path, "expected a scalar or a sequence of scalars");
}

std::vector<Override> overridesOf(const io::ConfigNode& map, const std::string& path) {
  if (!map.isMap()) fail(map.mark, path, "expected a mapping of case keys to values");
  std::vector<Override> o;
  for (const io::ConfigNode& c : map.children) o.push_back({c.key, flowText(c, io::joinKey(path, c.key))});
  return o;
}

Study readStudy(const fs::path& file) {
  const io::ConfigTree tree = io::ConfigTree::load(file);
  const io::ConfigNode* st = tree.root().find("study");
  if (!st || !st->isMap()) fail(st ? st->mark : io::Mark{file.string()}, "study", "a study file needs a 'study' mapping");
  for (const io::ConfigNode& c : st->children)
    if (!std::set<std::string>{"name", "case", "set", "matrix", "variants", "summary", "split"}.count(c.key))
      fail(c.key_mark, io::joinKey("study", c.key), "unknown key '" + c.key + "' (expected name, case, set, matrix, variants, summary, split)");
  Study s;
  s.name = file.stem().string();
  if (const io::ConfigNode* n = st->find("name")) {
    if (!n->isScalar() || n->text.empty()) fail(n->mark, "study.name", "expected a name");
    s.name = n->text;
  }
  const io::ConfigNode* c = st->find("case");
  if (!c || !c->isScalar()) fail(c ? c->mark : st->mark, "study.case", "the case file of the study is required");
  s.case_file = fs::absolute(file.parent_path() / c->text).lexically_normal();
  if (!fs::exists(s.case_file)) fail(c->mark, "study.case", "no such case file: " + s.case_file.string());
  std::vector<Override> common;
  if (const io::ConfigNode* n = st->find("set")) common = overridesOf(*n, "study.set");
  if (const io::ConfigNode* n = st->find("summary")) {
    if (!n->isSequence()) fail(n->mark, "study.summary", "expected a list of JSON pointers into the report (e.g. /cars/0/derailment_coefficient_max)");
    for (std::size_t i = 0; i < n->children.size(); ++i) {
      const io::ConfigNode& p = n->children[i];
      if (!p.isScalar() || p.text.empty() || p.text[0] != '/') fail(p.mark, io::joinIndex("study.summary", i), "expected a JSON pointer starting with '/'");
      s.summary.push_back(p.text);
    }
  }
  if (const io::ConfigNode* n = st->find("split")) {
    // One line run cut into chainage pieces run in parallel (instead of a matrix or a list).
    if (st->find("matrix") || st->find("variants")) fail(n->mark, "study.split", "a split study has no matrix or variants (its pieces are its variants)");
    if (!n->isMap()) fail(n->mark, "study.split", "expected {pieces: N, run_in: metres}");
    Split sp;
    for (const io::ConfigNode& k : n->children) {
      const std::string path = io::joinKey("study.split", k.key);
      char* end = nullptr;
      const double x = k.isScalar() ? std::strtod(k.text.c_str(), &end) : 0.0;
      if (!k.isScalar() || !end || *end != '\0') fail(k.mark, path, "expected a number");
      if (k.key == "pieces") {
        if (!(x >= 2 && x == std::floor(x) && x <= 1000)) fail(k.mark, path, "expected a whole number of pieces, 2 to 1000");
        sp.pieces = static_cast<int>(x);
      } else if (k.key == "run_in") {
        if (!(x > 0)) fail(k.mark, path, "expected a run-in distance > 0 (m)");
        sp.run_in = x;
      } else {
        fail(k.key_mark, path, "unknown key '" + k.key + "' (expected pieces, run_in)");
      }
    }
    if (sp.pieces == 0 || sp.run_in == 0) fail(n->mark, "study.split", "needs pieces and run_in");
    s.variants = splitVariants(s.case_file, common, sp, n->mark);
    s.split = sp;
    return s;
  }
  // The explicit list (or one empty variant), each × every combination of the matrix.
  std::vector<Variant> base;
  if (const io::ConfigNode* n = st->find("variants")) {
    if (!n->isSequence()) fail(n->mark, "study.variants", "expected a list of mappings of case keys to values");
    for (std::size_t i = 0; i < n->children.size(); ++i) {
      const std::string path = io::joinIndex("study.variants", i);
      base.push_back({overridesOf(n->children[i], path), n->children[i].mark, path});
    }
    if (base.empty()) fail(n->mark, "study.variants", "the list is empty: a study needs at least one variant");
  } else {
    base.push_back({{}, st->mark, "study"});
  }
  std::vector<Variant> all = base;
  if (const io::ConfigNode* m = st->find("matrix")) {
    if (!m->isMap() || m->children.empty()) fail(m->mark, "study.matrix", "expected a mapping of case keys to lists of values");
    for (const io::ConfigNode& k : m->children) {
      const std::string path = io::joinKey("study.matrix", k.key);
      if (!k.isSequence() || k.children.empty()) fail(k.mark, path, "expected a non-empty list of values");
      std::vector<Variant> next;
      for (const Variant& v : all)
        for (std::size_t i = 0; i < k.children.size(); ++i) {
          Variant w = v;
          w.overrides.push_back({k.key, flowText(k.children[i], io::joinIndex(path, i))});
          w.mark = k.children[i].mark;
          w.where = io::joinIndex(path, i);
          next.push_back(std::move(w));
        }
      all = std::move(next);
    }
  } else if (!st->find("variants")) {
    fail(st->mark, "study", "zero variants: give a 'matrix' or a 'variants' list");
  }
  for (Variant& v : all) v.overrides.insert(v.overrides.begin(), common.begin(), common.end());
  s.variants = std::move(all);
  return s;
}

std::vector<std::string> setArgs(const Variant& v) {
  std::vector<std::string> a;
  for (const Override& o : v.overrides) a.push_back(o.key + "=" + o.value);
  return a;
}

std::string variantName(std::size_t i) {
  char b[32];
  std::snprintf(b, sizeof b, "v%04zu", i + 1);
  return b;
}

// The exit status of a variant's last run, kept next to its run folder; -1 when it never ended.
fs::path statusPath(const fs::path& out, std::size_t i) { return out / (variantName(i) + ".status"); }
int readStatus(const fs::path& out, std::size_t i) {
  std::ifstream f(statusPath(out, i));
  int code = -1;
  return f >> code ? code : -1;
}
void writeStatus(const fs::path& out, std::size_t i, int code) { writeFileAtomically(statusPath(out, i), std::to_string(code) + "\n"); }

// MPI: the rank and size Open MPI (or another PMI launcher) gives each process; 0 and 1 alone.
int envInt(std::initializer_list<const char*> names, int fallback) {
  for (const char* n : names)
    if (const char* v = std::getenv(n)) return std::atoi(v);
  return fallback;
}

volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSweepSignal(int) { g_stop = 1; }

pid_t spawnVariant(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  std::vector<std::string> a = args;
  for (std::string& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  // Its own process group: a Ctrl-C at the terminal reaches the sweep only, which then asks each
  // variant once to stop at its next segment (a second signal would stop a run at once).
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  posix_spawnattr_setflags(&at, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&at, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, &at, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  if (rc != 0) throw IoError(std::string("sweep: cannot start ") + argv[0] + ": " + std::strerror(rc));
  return pid;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The summary, once every variant has ended (whichever process ends the last one writes it).
bool writeSummary(const Study& s, const fs::path& out) {
  std::vector<int> codes(s.variants.size());
  for (std::size_t i = 0; i < s.variants.size(); ++i)
    if ((codes[i] = readStatus(out, i)) < 0) return false;
  std::set<std::string> keyset;
  std::vector<std::string> keys;  // every overridden key, in first-seen order
  for (const Variant& v : s.variants)
    for (const Override& o : v.overrides)
      if (keyset.insert(o.key).second) keys.push_back(o.key);
  nlohmann::json list = nlohmann::json::array();
  std::ostringstream csv;
  csv << "variant,folder,exit_status,completed";
  for (const std::string& k : keys) csv << "," << csvField(k);
  csv << ",end_time_s,wall_time_s";
  for (const std::string& p : s.summary) csv << "," << csvField(p);
  csv << "\n";
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    const fs::path dir = out / variantName(i);
    nlohmann::json j = {{"variant", i + 1}, {"folder", variantName(i)}, {"exit_status", codes[i]}};
    nlohmann::json set = nlohmann::json::object();
    std::map<std::string, std::string> values;
    for (const Override& o : s.variants[i].overrides) set[o.key] = o.value, values[o.key] = o.value;
    j["set"] = set;
    nlohmann::json report;
    if (fs::exists(resultsPath(dir))) {
      try {
        report = buildReport(resultsPath(dir));
      } catch (const std::exception& e) {
        j["report_error"] = e.what();
      }
    }
    const bool done = report.is_object() && report["run"].value("completed", false);
    j["completed"] = done;
    if (report.is_object()) j["report"] = report;
    list.push_back(j);
    csv << (i + 1) << "," << variantName(i) << "," << codes[i] << "," << (done ? 1 : 0);
    for (const std::string& k : keys) csv << "," << csvField(values.count(k) ? values[k] : "");
    auto num = [&](const nlohmann::json::json_pointer& p) -> std::string {
      if (!report.is_object() || !report.contains(p)) return "";
      const nlohmann::json& v = report[p];
      if (v.is_number()) {
        char b[40];
        std::snprintf(b, sizeof b, "%.10g", v.get<double>());
        return b;
      }
      return v.is_null() ? "" : csvField(v.dump());
    };
    csv << "," << num(nlohmann::json::json_pointer("/run/end_time_s")) << "," << num(nlohmann::json::json_pointer("/run/wall_time_s"));
    for (const std::string& p : s.summary) csv << "," << num(nlohmann::json::json_pointer(p));
    csv << "\n";
  }
  const nlohmann::json summary = {{"study", s.name}, {"case", s.case_file.string()}, {"variants", list}};
  writeFileAtomically(out / "summary.json", summary.dump(2) + "\n");
  writeFileAtomically(out / "summary.csv", csv.str());
  return true;
}

// A split study's pieces joined: the line's per-km table (line_statistics.csv: each km from the
// piece that owns it, a `piece` column added) and the comparison where the pieces overlap
// (split.json): every km and car that a piece ran in its run-in and its neighbour owns, with
// the same number of rows in both, each quantity's two values and their relative difference —
// how far the run-in's start transient still reaches.
void joinSplit(const Study& s, const fs::path& out) {
  const Split& sp = *s.split;
  std::vector<Eigen::MatrixXd> tables;
  std::vector<std::string> cols;
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    const io::ResultsReader r(resultsPath(out / variantName(i)));
    tables.push_back(r.read("statistics/per_km"));
    cols = r.columns("statistics/per_km");
  }
  const auto col = [&](const char* name) { return static_cast<Eigen::Index>(std::find(cols.begin(), cols.end(), name) - cols.begin()); };
  const Eigen::Index km = col("km_from"), car = col("car"), samples = col("samples");
  const Eigen::Index first_quantity = col("yq_max");
  auto owner = [&](double from) {
    int p = 0;
    while (p + 1 < sp.pieces && from >= sp.cut[static_cast<std::size_t>(p) + 1]) ++p;
    return p;
  };
  std::ostringstream csv;
  csv << "piece";
  for (const std::string& c : cols) csv << "," << c;
  csv << "\n";
  for (std::size_t i = 0; i < tables.size(); ++i)
    for (Eigen::Index r = 0; r < tables[i].rows(); ++r) {
      if (owner(tables[i](r, km)) != static_cast<int>(i)) continue;
      csv << (i + 1);
      for (Eigen::Index c = 0; c < tables[i].cols(); ++c) csv << "," << exact(tables[i](r, c));
      csv << "\n";
    }
  writeFileAtomically(out / "line_statistics.csv", csv.str());
  nlohmann::json overlap = nlohmann::json::array();
  nlohmann::json worst = nlohmann::json::object(), worst_last = nlohmann::json::object();
  for (std::size_t i = 1; i < tables.size(); ++i) {
    const Eigen::MatrixXd &a = tables[i - 1], &b = tables[i];
    for (Eigen::Index rb = 0; rb < b.rows(); ++rb) {
      if (owner(b(rb, km)) != static_cast<int>(i) - 1) continue;  // in piece i's run-in
      for (Eigen::Index ra = 0; ra < a.rows(); ++ra) {
        if (a(ra, km) != b(rb, km) || a(ra, car) != b(rb, car) || a(ra, samples) != b(rb, samples)) continue;
        nlohmann::json row = {{"pieces", {i, i + 1}}, {"km_from", a(ra, km)}, {"car", static_cast<int>(a(ra, car))},
                              {"run_in_end_distance_m", sp.cut[i] - a(ra, km)}};
        const bool last = sp.cut[i] - a(ra, km) <= 1000.0;
        for (Eigen::Index q = first_quantity; q < a.cols(); ++q) {
          const double x = a(ra, q), y = b(rb, q);
          const double rel = std::abs(y - x) / std::max(std::abs(x), 1e-300);
          row[cols[static_cast<std::size_t>(q)]] = {{"owner", x}, {"run_in", y}, {"relative_difference", x == y ? 0.0 : rel}};
          double& w = worst[cols[static_cast<std::size_t>(q)]].is_number() ? worst[cols[static_cast<std::size_t>(q)]].get_ref<double&>() : (worst[cols[static_cast<std::size_t>(q)]] = 0.0).get_ref<double&>();
          w = std::max(w, x == y ? 0.0 : rel);
          if (last) {
            double& wl = worst_last[cols[static_cast<std::size_t>(q)]].is_number() ? worst_last[cols[static_cast<std::size_t>(q)]].get_ref<double&>()
                                                                                 : (worst_last[cols[static_cast<std::size_t>(q)]] = 0.0).get_ref<double&>();
            wl = std::max(wl, x == y ? 0.0 : rel);
          }
        }
        overlap.push_back(std::move(row));
      }
    }
  }
  nlohmann::json pieces = nlohmann::json::array();
  for (int i = 0; i < sp.pieces; ++i) pieces.push_back({{"piece", i + 1}, {"folder", variantName(static_cast<std::size_t>(i))},
                                                        {"owns_from_m", i == 0 ? -1e300 : sp.cut[static_cast<std::size_t>(i)]},
                                                        {"owns_to_m", i + 1 == sp.pieces ? 1e300 : sp.cut[static_cast<std::size_t>(i) + 1]}});
  const nlohmann::json j = {{"run_in_m", sp.run_in}, {"cuts_m", sp.cut}, {"pieces", pieces},
                            {"max_relative_difference", worst}, {"max_relative_difference_last_run_in_km", worst_last}, {"overlap", overlap}};
  writeFileAtomically(out / "split.json", j.dump(2) + "\n");
}

}  // namespace

int sweep(const SweepOptions& o) {
  const Study s = readStudy(o.study_file);
  // Every variant is checked against the case before anything is written or run.
  for (const Variant& v : s.variants) {
    try {
      (void)loadCase(s.case_file, setArgs(v));
    } catch (const InputError& e) {
      fail(v.mark, v.where, std::string("this variant of ") + s.case_file.string() + " is not a valid case: " + e.what());
    }
  }
  if (o.check_only) {
    std::printf("%s: study %s, %zu valid variants of %s\n", o.study_file.string().c_str(), s.name.c_str(), s.variants.size(), s.case_file.string().c_str());
    return 0;
  }
  const fs::path out = o.output_dir.empty() ? fs::path("results") / s.name : o.output_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw IoError("cannot create " + out.string() + ": " + ec.message());
  const int rank = envInt({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}, 0);
  const int size = std::max(1, envInt({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}, 1));
  const int threads = std::max(1, o.threads);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, cores / threads);
  std::error_code se;
  const fs::path self = fs::read_symlink("/proc/self/exe", se);
  if (se) throw IoError("sweep: cannot find the hstsim executable (/proc/self/exe): " + se.message());

  // This process's share: variants i with i mod size = rank, those not completed yet.
  std::vector<std::size_t> todo;
  std::size_t skipped = 0;
  for (std::size_t i = static_cast<std::size_t>(rank); i < s.variants.size(); i += static_cast<std::size_t>(size)) {
    if (runCompleted(out / variantName(i))) {
      if (readStatus(out, i) != 0) writeStatus(out, i, 0);
      ++skipped;
    } else {
      todo.push_back(i);
    }
  }
  if (o.progress)
    std::fprintf(stderr, "sweep %s: %zu variants (rank %d of %d: %zu to run, %zu already complete), %d at a time, %d thread(s) each\n",
                 s.name.c_str(), s.variants.size(), rank, size, todo.size(), skipped, jobs, threads);

  struct sigaction sa {}, old_int{}, old_term{};
  sa.sa_handler = onSweepSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns on the signal
  g_stop = 0;
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool forwarded = false, failed = false;
  while (next < todo.size() || !running.empty()) {
    while (!g_stop && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = todo[next++];
      const fs::path dir = out / variantName(i);
      std::vector<std::string> args = {self.string()};
      if (fs::exists(effectiveCasePath(dir))) {
        // Started before: continue from its newest checkpoint (or from t0 if it had none).
        args.insert(args.end(), {"restart", dir.string(), "-q", "--threads", std::to_string(threads)});
      } else {
        args.insert(args.end(), {"run", s.case_file.string(), "-q", "--overwrite", "-o", dir.string(), "--threads", std::to_string(threads)});
        for (const std::string& kv : setArgs(s.variants[i])) args.insert(args.end(), {"--set", kv});
      }
      fs::create_directories(dir, ec);
      fs::remove(statusPath(out, i), ec);
      running[spawnVariant(args, out / (variantName(i) + ".log"))] = i;
    }
    if (g_stop && !forwarded) {
      for (const auto& [pid, i] : running) kill(pid, SIGTERM);
      forwarded = true;
    }
    if (running.empty()) break;
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw IoError(std::string("sweep: waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 1;
    writeStatus(out, it->second, code);
    if (code != 0) failed = true;
    if (o.progress)
      std::fprintf(stderr, "sweep %s: %s %s (exit %d)\n", s.name.c_str(), variantName(it->second).c_str(),
                   code == 0 ? "done" : code == 130 ? "interrupted (checkpoint written)" : "FAILED", code);
    running.erase(it);
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (g_stop) {
    std::fprintf(stderr, "sweep %s: interrupted; 'hstsim sweep %s' again continues it\n", s.name.c_str(), o.study_file.string().c_str());
    return static_cast<int>(ExitCode::kInterrupted);
  }
  // The last process to end a variant finds every status written and writes the summary (under
  // a lock: ranks may end together).
  const fs::path lock = out / ".summary.lock";
  const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR, 0644);
  if (fd < 0) throw IoError("cannot open " + lock.string());
  flock(fd, LOCK_EX);
  const bool wrote = writeSummary(s, out);
  bool split_failed = false;
  if (wrote && s.split) {
    bool all = true;
    for (std::size_t i = 0; i < s.variants.size(); ++i) all = all && readStatus(out, i) == 0;
    if (all) joinSplit(s, out);
    split_failed = !all;
  }
  flock(fd, LOCK_UN);
  ::close(fd);
  if (o.progress && wrote) std::fprintf(stderr, "sweep %s: summary in %s and %s\n", s.name.c_str(), (out / "summary.csv").c_str(), (out / "summary.json").c_str());
  if (o.progress && wrote && s.split && !split_failed)
    std::fprintf(stderr, "sweep %s: the pieces joined: %s (per km), %s (the overlaps compared)\n", s.name.c_str(), (out / "line_statistics.csv").c_str(),
                 (out / "split.json").c_str());
  if (failed) return 2;
  for (std::size_t i = 0; i < s.variants.size(); ++i)
    if (readStatus(out, i) > 0) return 2;
  return 0;
}

}  // namespace hstsim::app
