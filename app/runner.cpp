#include "app/runner.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include "app/line_table.hpp"
#include "app/progress.hpp"
#include "app/simulation.hpp"
#include "hstsim/build_info.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/core/stop_request.hpp"
#include "hstsim/io/checkpoint_store.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "hstsim/io/results_file.hpp"
#include "hstsim/io/xdmf_writer.hpp"

namespace hstsim::app {

namespace fs = std::filesystem;

std::optional<StopRequest> stopRequest(const Scheduler& sch) {
  std::optional<StopRequest> first;
  for (const Component* c : sch.components())
    if (const auto* source = dynamic_cast<const StopSource*>(c))
      if (auto r = source->stopRequest(); r && (!first || r->time < first->time)) first = std::move(r);
  return first;
}

namespace {

std::atomic<int> g_signal{0};

extern "C" void onSignal(int sig) {
  if (g_signal.exchange(sig) != 0) {
    // A second signal: the user insists; stop now (the last checkpoint stays usable).
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

class SignalGuard {
 public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction sa{};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_{}, old_term_{};
};

std::string readFile(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path.string() + ": cannot read");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string nowIso() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

double peakMemoryMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The macro-step loop shared by fresh and restarted runs.
class Run {
 public:
  Run(const CaseConfig& cfg, std::string effective_yaml, fs::path dir, int threads, bool progress)
      : Run(cfg, std::move(effective_yaml), std::move(dir), std::make_unique<Simulation>(cfg, threads), progress) {}
  // With the simulation already built (a fresh run builds it before anything is written, to find
  // model-level input errors first, and then runs that one instead of building it twice).
  Run(const CaseConfig& cfg, std::string effective_yaml, fs::path dir, std::unique_ptr<Simulation> sim, bool progress)
      : cfg_(cfg), effective_(std::move(effective_yaml)), dir_(std::move(dir)), plan_(stepPlan(cfg)), owned_(std::move(sim)),
        sim_(*owned_), progress_(cfg.simulation.start_time, cfg.simulation.duration, progress),
        store_(checkpointDir(dir_), cfg.checkpoint.keep) {}

  int start() {
    results_ = io::ResultsFile::create(resultsPath(dir_), resultsOptions());
    describeRun();
    describeInputs();
    describeWind();
    sim_.declareOutputs(*results_);
    sim_.initialize();
    declareFields();  // after initialize: moving meshes (the cars) take their place at t0
    sim_.recordOutputs(*results_);  // row 0: the initial state
    if (plan_.fieldStep(0)) sim_.recordFields(*results_);
    return loop();
  }

  int resume(const fs::path& checkpoint) {
    const StateArchive archive = io::CheckpointStore::read(checkpoint);
    if (archive.string("case/effective") != effective_) {
      throw InputError(checkpoint.string() + ": checkpoint belongs to a different case than " +
                       effectiveCasePath(dir_).string());
    }
    std::map<std::string, std::int64_t> rows;
    const std::string prefix = "output/rows/";
    for (const auto& [key, value] : archive.allInts())
      if (key.rfind(prefix, 0) == 0) rows[key.substr(prefix.size())] = value.at(0);
    results_ = io::ResultsFile::reopenForRestart(resultsPath(dir_), resultsOptions(), rows);
    sim_.declareOutputs(*results_);
    sim_.scheduler().initialize();
    declareFields();
    sim_.scheduler().restore(archive);
    sim_.loadStatistics(archive);
    results_->setAttribute("restarted_from", checkpoint.string());
    std::fprintf(stderr, "hstsim: continuing from %s (t = %.6g s)\n", checkpoint.c_str(), sim_.scheduler().time());
    return loop();
  }

 private:
  io::ResultsOptions resultsOptions() const {
    io::ResultsOptions o;
    o.block_rows = cfg_.output.block_rows;
    o.compression = cfg_.output.compression;
    return o;
  }

  // Snapshots: the series of the meshes' displacements, and their reference points and cells
  // as tables (kept as written on a restart).
  void declareFields() {
    for (const FieldMesh& m : sim_.declareFields(*results_)) {
      const std::string g = "fields/" + m.name + "/";
      results_->writeTable({g + "points", "m", m.description + ": reference position of every point (x chainage, y left, z up)", {"x", "y", "z"}},
                           m.points, m.pointCount());
      std::vector<double> cells(m.cells.begin(), m.cells.end());
      std::vector<std::string> cols;
      for (int i = 0; i < m.pointsPerCell(); ++i) cols.push_back("point_" + std::to_string(i));
      results_->writeTable({g + "cells", "-", m.description + ": point indices (0-based, rows of fields/" + m.name + "/points) of every cell", cols},
                           cells, m.cellCount());
    }
  }

  // ParaView files from the snapshots recorded so far (also after a failure or an interruption,
  // so the part that ran can be looked at). A failure here does not change the run's outcome.
  void writeFieldFiles() {
    if (!cfg_.output.fields) return;
    try {
      for (const auto& f : io::writeXdmf(resultsPath(dir_), dir_)) std::fprintf(stderr, "paraview: %s\n", f.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hstsim: warning: could not write the ParaView files: %s\n", e.what());
    }
  }

  void describeRun() {
    results_->setAttribute("hstsim_version", build::kVersion);
    results_->setAttribute("git_revision", build::kGitRevision);
    results_->setAttribute("build", std::string(build::kBuildType) + ", " + build::kCompiler +
                                        ", SUNDIALS " + build::kSundialsVersion + ", HDF5 " + build::kHdf5Version +
                                        ", Eigen " + build::kEigenVersion);
    results_->setAttribute("effective_case", effective_);
    results_->setAttribute("case_name", cfg_.info.name);
    results_->setAttribute("case_description", cfg_.info.description);
    results_->setAttribute("started_at", nowIso());
    results_->setAttribute("random_seeds", "none (this case has no random inputs)");
    results_->setAttribute("completed", 0.0);
  }

  // The random inputs as the run used them: the track irregularity's samples (both rails'
  // components on their grid) and the one-sided PSD it was generated from over the generated
  // band, so that a run can be checked and reproduced from its results alone.
  void describeInputs() {
    const line::TrackIrregularity* ir = sim_.irregularity();
    if (!ir || !cfg_.line) return;
    const char* spectra[] = {"chinese_hsr", "german_low", "german_high"};
    if (!cfg_.line->sections.empty()) {
      // Each section's seed as it ran (its own, or the line's).
      std::string seeds;
      for (std::size_t i = 0; i < cfg_.line->sections.size(); ++i) {
        const line::LineSection& sec = cfg_.line->sections[i];
        if (!sec.irregularity && !cfg_.line->irregularity) continue;
        if (sec.irregularity && !sec.irregularity->file.empty()) {
          seeds += (seeds.empty() ? "" : "; ") + std::string("line.sections[") + std::to_string(i) + "]: measured " + sec.irregularity->file;
          continue;
        }
        const int seed = sec.irregularity ? sec.irregularity->seed : static_cast<int>(cfg_.line->irregularity->seed);
        const int sp = static_cast<int>(sec.irregularity ? sec.irregularity->spectrum : cfg_.line->irregularity->spectrum);
        seeds += (seeds.empty() ? "" : "; ") + std::string("line.sections[") + std::to_string(i) + "]: seed " + std::to_string(seed) + " (" + spectra[sp] + ")";
      }
      results_->setAttribute("random_seeds", seeds + " (random phases from a 64-bit Mersenne twister)");
    }
    if (cfg_.line->sections.empty() && cfg_.line->irregularity) {
      const line::IrregularityConfig& ic = *cfg_.line->irregularity;
      results_->setAttribute("random_seeds", "line.irregularity.seed = " + std::to_string(ic.seed) + " (" + spectra[static_cast<int>(ic.spectrum)] +
                                                 ", random phases from a 64-bit Mersenne twister)");
    }
    using C = line::IrregularityComponent;
    const C order[4] = {C::kVertical, C::kCrossLevel, C::kAlignment, C::kGauge};
    const std::size_t n = ir->samples(C::kVertical).size();
    std::vector<double> rows(n * 5);
    for (std::size_t i = 0; i < n; ++i) {
      rows[5 * i] = ir->start() + ir->spacing() * static_cast<double>(i);
      for (int c = 0; c < 4; ++c) rows[5 * i + 1 + static_cast<std::size_t>(c)] = ir->samples(order[c])[i];
    }
    results_->writeTable({"line/irregularity", "m",
                          "Track irregularity the run used (" + ir->source() + "): chainage, vertical profile, cross level (left rail higher +), alignment, gauge (widening +)",
                          {"chainage", "vertical", "cross_level", "alignment", "gauge"}},
                         rows, n);
    if (!cfg_.line->irregularity) return;
    const line::IrregularityConfig& ic = *cfg_.line->irregularity;
    const std::string spectrum = spectra[static_cast<int>(ic.spectrum)];
    // The spectrum on 200 log-spaced spatial frequencies of the generated band, × scale².
    constexpr std::size_t kLines = 200;
    const double f0 = 1.0 / ic.wavelength_max, f1 = 1.0 / ic.wavelength_min;
    std::vector<double> psd(kLines * 5);
    for (std::size_t k = 0; k < kLines; ++k) {
      const double f = f0 * std::pow(f1 / f0, static_cast<double>(k) / static_cast<double>(kLines - 1));
      psd[5 * k] = f;
      for (int c = 0; c < 4; ++c) psd[5 * k + 1 + static_cast<std::size_t>(c)] = ic.scale * ic.scale * line::irregularityPsd(ic.spectrum, order[c], f);
    }
    results_->writeTable({"line/irregularity_spectrum", "m^2/(1/m)",
                          "One-sided PSD the irregularity was generated from (" + spectrum + ", x scale^2), per spatial frequency (1/m, first column)",
                          {"frequency", "vertical", "cross_level", "alignment", "gauge"}},
                         psd, kLines);
  }

  // The case's wind field as the run used it: its describe() pairs as attributes (model,
  // parameters, the gust's constants with their provenance, the turbulence's seed); the
  // turbulence seed is added to random_seeds.
  void describeWind() {
    const wind::WindField* w = sim_.windField();
    if (!w) return;
    for (const auto& [key, value] : w->describe()) results_->setAttribute(key, value);
    if (cfg_.wind && cfg_.wind->turbulence) {
      const std::string seed = "wind.turbulence.seed = " + std::to_string(cfg_.wind->turbulence->seed) +
                               " (Shinozuka-Deodatis, random phases from a 64-bit Mersenne twister)";
      const bool irregular = sim_.irregularity() && cfg_.line && cfg_.line->irregularity;
      if (irregular) {
        const line::IrregularityConfig& ic = *cfg_.line->irregularity;
        results_->setAttribute("random_seeds", "line.irregularity.seed = " + std::to_string(ic.seed) + "; " + seed);
      } else {
        results_->setAttribute("random_seeds", seed);
      }
    }
  }

  void checkpoint() {
    results_->flush();  // the file on disk now holds every row the checkpoint counts
    StateArchive a;
    sim_.scheduler().save(a);
    for (const auto& [path, n] : results_->rowCounts()) a.putInt("output/rows/" + path, n);
    sim_.saveStatistics(a);
    a.putString("case/effective", effective_);
    last_checkpoint_ = store_.write(a, sim_.scheduler().time(), sim_.scheduler().stepIndex());
  }

  int loop() {
    Scheduler& sch = sim_.scheduler();
    SignalGuard signals;
    // Test hooks (tests/app): a real SIGKILL or SIGTERM raised at a chosen macro step, so the
    // interruption tests hit a known place between checkpoints instead of a timing race.
    const char* kill_hook = std::getenv("HSTSIM_TEST_KILL_AT_STEP");
    const char* term_hook = std::getenv("HSTSIM_TEST_SIGNAL_AT_STEP");
    const long kill_at = kill_hook ? std::atol(kill_hook) : -1;
    const long term_at = term_hook ? std::atol(term_hook) : -1;
    using clock = std::chrono::steady_clock;
    const auto wall0 = clock::now();
    double integrate_s = 0, output_s = 0;
    const std::int64_t first = sch.stepIndex();
    int code = 0;
    // A result that ends the run (a derailment): a restart from the checkpoint written at it
    // finds it again in the restored state and ends at once.
    std::optional<StopRequest> stop = stopRequest(sch);
    try {
      while (!stop && sch.stepIndex() < plan_.total) {
        const auto t0 = clock::now();
        sch.step();
        const auto t1 = clock::now();
        const std::int64_t k = sch.stepIndex();
        if (k % plan_.output_every == 0) sim_.recordOutputs(*results_);
        if (plan_.fieldStep(k)) sim_.recordFields(*results_);
        if (k % plan_.checkpoint_every == 0 && k < plan_.total) checkpoint();
        output_s += std::chrono::duration<double>(clock::now() - t1).count();
        integrate_s += std::chrono::duration<double>(t1 - t0).count();
        progress_.update(sch.time());
        if (k == kill_at) std::raise(SIGKILL);
        if (k == term_at) std::raise(SIGTERM);
        if ((stop = stopRequest(sch))) {
          if (!(k % plan_.checkpoint_every == 0 && k < plan_.total)) checkpoint();  // (else just written)
          break;
        }
        if (g_signal != 0 && sch.atSegmentBoundary() && k < plan_.total) {
          checkpoint();
          code = static_cast<int>(ExitCode::kInterrupted);
          break;
        }
      }
      sch.synchronize();  // the run may end inside the interval of a component running beside
    } catch (const SolverError&) {
      // Keep every row computed so far; the last checkpoint is untouched.
      progress_.finish();
      results_->setAttribute("failed_at", sch.time());
      results_->close();
      writeFieldFiles();
      std::fprintf(stderr, "\nhstsim: results up to the failure are in %s\n", resultsPath(dir_).c_str());
      if (!last_checkpoint_.empty()) std::fprintf(stderr, "hstsim: the last checkpoint is intact: %s\n", last_checkpoint_.c_str());
      throw;
    }
    progress_.finish();
    const double wall = std::chrono::duration<double>(clock::now() - wall0).count();
    const double simulated = sch.timeAt(sch.stepIndex()) - sch.timeAt(first);
    const IntegratorStatistics st = sim_.statistics();
    results_->setAttribute("completed", code == 0 && !stop ? 1.0 : 0.0);
    // The per-km / per-section statistics once the run has ended (not at an interruption: a
    // restart continues their accumulators from the checkpoint and writes them at its end).
    if (code == 0 && sim_.lineStatistics())
      for (const auto& t : sim_.lineStatistics()->tables()) results_->writeTable(t.spec, t.values, t.rows);
    if (code == 0 && sim_.structureStatistics())
      for (const auto& t : sim_.structureStatistics()->tables()) results_->writeTable(t.spec, t.values, t.rows);
    if (stop) {
      results_->setAttribute("stopped_by", stop->kind);
      results_->setAttribute("stop_message", stop->message);
      for (const auto& [key, value] : stop->text) results_->setAttribute(stop->kind + "_" + key, value);
      for (const auto& [key, value] : stop->numbers) results_->setAttribute(stop->kind + "_" + key, value);
    }
    results_->setAttribute("wall_time_s", wall);
    results_->setAttribute("simulated_time_s", simulated);
    results_->setAttribute("macro_steps", static_cast<double>(sch.stepIndex() - first));
    results_->setAttribute("integrator_steps", static_cast<double>(st.steps));
    results_->setAttribute("integration_time_s", integrate_s);
    results_->setAttribute("output_time_s", output_s);
    results_->setAttribute("peak_memory_mib", peakMemoryMiB());
    // The split by subsystem (Gauss–Seidel order): each component's advance, and the exchanges
    // that feed it, over this process's part of the run.
    std::string names;
    for (std::size_t i = 0; i < sch.components().size(); ++i) {
      const std::string& n = sch.components()[i]->name();
      names += (i ? "," : "") + n;
      results_->setAttribute("time_advance_" + n + "_s", sch.advanceSeconds()[i]);
      results_->setAttribute("time_exchange_" + n + "_s", sch.exchangeSeconds()[i]);
    }
    results_->setAttribute("components", names);
    // Components that ran beside the others (Scheduler): their advance time above is the worker's.
    std::string beside;
    for (std::size_t i = 0; i < sch.components().size(); ++i)
      if (sch.runsBeside(i)) beside += (beside.empty() ? "" : ",") + sch.components()[i]->name();
    results_->setAttribute("components_beside", beside);
    results_->setAttribute("beside_on_worker", sch.hasWorker() ? 1.0 : 0.0);
    results_->setAttribute("time_waiting_for_beside_s", sch.besideWaitSeconds());
    if (const auto* f = sim_.fsiCoupling()) {
      // Implicit fluid-structure iterations (coupling/fsi): totals over this process's run.
      const auto& fs = f->statistics();
      results_->setAttribute("fsi_windows", static_cast<double>(fs.windows));
      results_->setAttribute("fsi_iterations", static_cast<double>(fs.iterations));
      results_->setAttribute("fsi_unconverged_windows", static_cast<double>(fs.unconverged_windows));
      if (fs.unconverged_windows > 0)
        std::fprintf(stderr, "\nhstsim: warning: coupling %s: %lld coupling window(s) did not converge in %d iterations (first at t = %.6g s); accepted (fsi.coupling.on_max_iterations: warn)\n",
                     f->name().c_str(), static_cast<long long>(fs.unconverged_windows), f->config().max_iterations, fs.first_unconverged_time);
    }
    results_->flush();
    results_->close();
    writeFieldFiles();

    std::fprintf(stderr, "\n");
    if (stop) {
      std::fprintf(stderr, "hstsim: %s\n", stop->message.c_str());
      std::fprintf(stderr, "hstsim: the run ends here (a result, not a failure)%s%s\n", last_checkpoint_.empty() ? "" : "; checkpoint ",
                   last_checkpoint_.c_str());
    }
    if (code != 0) {
      std::fprintf(stderr, "hstsim: interrupted at t = %.6g s; checkpoint %s\n", sch.time(), last_checkpoint_.c_str());
      std::fprintf(stderr, "hstsim: continue with: hstsim restart %s\n", dir_.c_str());
    }
    std::fprintf(stderr,
                 "summary: simulated %.6g s in %.3f s wall (%.1fx real time); %lld macro steps, %ld integrator "
                 "steps, %ld KLU factorisations; integration %.1f %%, output %.1f %%; peak memory %.0f MiB\n",
                 simulated, wall, simulated / wall, static_cast<long long>(sch.stepIndex() - first), st.steps,
                 st.linear_solver_setups, 100 * integrate_s / wall, 100 * output_s / wall, peakMemoryMiB());
    std::fprintf(stderr, "results: %s\n", resultsPath(dir_).c_str());
    std::fprintf(stderr, "checkpoints: %s\n", checkpointDir(dir_).c_str());
    return code;
  }

  CaseConfig cfg_;
  std::string effective_;
  fs::path dir_;
  StepPlan plan_;
  std::unique_ptr<Simulation> owned_;
  Simulation& sim_;
  Progress progress_;
  io::CheckpointStore store_;
  std::unique_ptr<io::ResultsFile> results_;
  fs::path last_checkpoint_;
};

int resolveThreads(int requested, const CaseConfig& c) { return requested > 0 ? requested : c.simulation.threads; }

}  // namespace

void writeFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) throw IoError("cannot write " + tmp.string());
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw IoError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  // The rename is durable only once the folder is on disk too (as for checkpoints).
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

bool runCompleted(const fs::path& dir) {
  if (!fs::exists(resultsPath(dir))) return false;
  try {
    const io::ResultsReader r(resultsPath(dir));
    return r.hasAttribute("completed") && r.numericAttribute("completed") == 1.0;
  } catch (const std::exception&) {
    return false;  // a results file cut short by a kill: not complete
  }
}


namespace {
// The position of a key path below the root (for errors after reading), or the file.
io::Mark markOf(const io::ConfigTree& tree, const fs::path& file, std::initializer_list<std::string> path, int index = -1, const char* leaf = nullptr) {
  const io::ConfigNode* n = &tree.root();
  for (const std::string& k : path) {
    n = n ? n->find(k) : nullptr;
  }
  if (n && index >= 0) n = n->isSequence() && static_cast<std::size_t>(index) < n->children.size() ? &n->children[static_cast<std::size_t>(index)] : nullptr;
  if (n && leaf) {
    const io::ConfigNode* l = n->find(leaf);
    if (l) n = l;
  }
  return n ? n->mark : io::Mark{file.string()};
}

// line.sections_table read into line.sections (true when it was); girder files made absolute
// and checked.
bool expandLine(const io::ConfigTree& tree, const fs::path& file, LineConfig& line) {
  bool expanded = false;
  if (!line.sections_table.empty()) {
    const io::Mark m = markOf(tree, file, {"line", "sections_table"});
    if (!line.sections.empty()) throw InputError(io::formatError(m, "line.sections_table", "give the sections either in line.sections or in a table, not both"));
    fs::path t = line.sections_table;
    // Relative to the file that names it (a line file included from the case).
    // (From --set: relative to the case file, like every data file of the case.)
    if (t.is_relative()) t = (fs::is_regular_file(m.file) ? fs::path(m.file).parent_path() : file.parent_path()) / t;
    if (!fs::exists(t)) throw InputError(io::formatError(m, "line.sections_table", "no such sections table: " + t.string()));
    line.sections = readSectionsTable(t);
    line.sections_table.clear();
    line.sections_table_read = fs::absolute(t).lexically_normal().string();
    expanded = true;
  }
  for (std::size_t i = 0; i < line.sections.size(); ++i) {
    line::LineSection& sec = line.sections[i];
    if (!sec.irregularity || sec.irregularity->file.empty()) continue;
    // A measured irregularity: relative to the file that names it, readable (its own errors at
    // its line:column), covering its section.
    const std::string key = "line.sections[" + std::to_string(i) + "].irregularity.file";
    io::Mark m = expanded ? io::Mark{line.sections_table_read} : markOf(tree, file, {"line", "sections"}, static_cast<int>(i), "irregularity");
    if (!expanded)
      if (const io::ConfigNode* l = tree.root().find("line"))
        if (const io::ConfigNode* ss = l->find("sections"); ss && ss->isSequence() && i < ss->children.size())
          if (const io::ConfigNode* ir = ss->children[i].find("irregularity"))
            if (const io::ConfigNode* f = ir->find("file")) m = f->mark;
    std::string& f = sec.irregularity->file;
    if (fs::path(f).is_relative()) f = ((fs::is_regular_file(m.file) ? fs::path(m.file).parent_path() : file.parent_path()) / f).string();
    f = fs::absolute(f).lexically_normal().string();
    if (!fs::is_regular_file(f)) throw InputError(io::formatError(m, key, "no such measured irregularity file: " + f));
    const line::TrackIrregularity t = readMeasuredIrregularity(f);
    constexpr double kJoin = 1e-6;  // m, as the sections' own joins
    if (t.start() > sec.from + kJoin || t.end() < sec.to - kJoin)
      throw InputError(io::formatError(m, key, "the measured file covers " + line::detail::num(t.start()) + " .. " + line::detail::num(t.end()) +
                                                    " m, shorter than its section " + line::detail::num(sec.from) + " .. " + line::detail::num(sec.to) +
                                                    " m: it must cover the whole section"));
  }
  for (std::size_t i = 0; i < line.sections.size(); ++i) {
    std::string& g = line.sections[i].girder;
    if (g.empty()) continue;
    const io::Mark m = markOf(tree, file, {"line", "sections"}, static_cast<int>(i), "girder");
    if (fs::path(g).is_relative()) g = ((fs::is_regular_file(m.file) ? fs::path(m.file).parent_path() : file.parent_path()) / g).string();
    g = fs::absolute(g).lexically_normal().string();
    if (!fs::exists(g))
      throw InputError(io::formatError(expanded ? io::Mark{line.sections_table_read} : m, "line.sections[" + std::to_string(i) + "].girder",
                                       "unknown girder type: no such file " + g + " (cases/library/bridge_*.yaml are the girder types)"));
  }
  return expanded;
}

// A track or bridge model on a line with sections takes its structure from the sections under
// its window (line_sections.hpp structureWindow): the viaduct's first abutment and spans, the
// track's foundation; a window across a structure boundary is refused.
void deriveStructure(const io::ConfigTree& tree, const fs::path& file, CaseConfig& c) {
  if (!c.track && !c.bridge) return;
  double s0 = 0, s1 = 0;
  if (c.track) {
    // The slabs at the start, and (sliding window) as far as the lead car runs.
    s0 = c.track->start;
    s1 = s0 + c.track->slab_count * (c.track->slab.length + c.track->slab_gap);
    if (c.multibody_train) s1 = std::max(s1, c.multibody_train->start + c.multibody_train->speed * (c.simulation.start_time + c.simulation.duration));
  } else {
    s0 = c.bridge->start;
    s1 = s0;
    for (double x : c.bridge->spans) s1 += x;
  }
  const line::StructureWindow w = line::structureWindow(c.line->sections, s0, s1);
  const io::Mark m = markOf(tree, file, {c.track ? "track" : "bridge"});
  if (!w.error.empty()) throw InputError(io::formatError(m, c.track ? "track" : "bridge", w.error));
  if (w.structure == line::Structure::kTunnel)
    throw InputError(io::formatError(m, c.track ? "track" : "bridge", "the window lies in a tunnel: the track models have no tunnel foundation (a rigid base); run it on rigid track"));
  if (c.track) c.track->foundation = w.structure == line::Structure::kViaduct ? track::Foundation::kViaduct : track::Foundation::kEmbankment;
  if (w.structure == line::Structure::kViaduct) {
    if (!c.bridge) throw InputError(io::formatError(m, "bridge", "the track lies on a viaduct of the line (" + w.girder + "): give a bridge section (include its girder file)"));
    c.bridge->start = w.start;
    c.bridge->spans = w.spans;
  } else if (c.bridge && !c.track) {
    throw InputError(io::formatError(m, "bridge", "the bridge's window lies on an embankment of the line, not on a viaduct"));
  }
}
}  // namespace

CaseConfig loadCase(const fs::path& file, const std::vector<std::string>& overrides) {
  const io::ConfigTree tree = io::ConfigTree::load(file, overrides);
  CaseConfig c;
  io::readConfig(tree, c);
  // Data files named in the case are relative to the case file (like includes); the effective
  // case keeps them absolute, so a restart works from any folder.
  if (c.aerodynamics)
    for (const auto& [f, key] : {std::pair{&c.aerodynamics->tables.head, "head"}, std::pair{&c.aerodynamics->tables.middle, "middle"},
                                 std::pair{&c.aerodynamics->tables.tail, "tail"}}) {
      if (f->empty()) continue;
      if (fs::path(*f).is_relative()) *f = fs::absolute(file.parent_path() / *f).lexically_normal().string();
      // A ground configuration without its table file: the key's position, not only the path.
      if (!fs::exists(*f)) {
        const io::ConfigNode* a = tree.root().find("aerodynamics");
        const io::ConfigNode* t = a ? a->find("tables") : nullptr;
        const io::ConfigNode* n = t ? t->find(key) : nullptr;
        throw InputError(io::formatError(n ? n->mark : io::Mark{file.string()}, std::string("aerodynamics.tables.") + key,
                                         "no such coefficient table file: " + *f + " (cases/library/aero has <position>_<ground>.csv for every ground configuration)"));
      }
    }
  if (c.earthquake && !c.earthquake->motion.file.empty() && fs::path(c.earthquake->motion.file).is_relative())
    c.earthquake->motion.file = fs::absolute(file.parent_path() / c.earthquake->motion.file).lexically_normal().string();
  if (c.fsi && !c.fsi->file.empty() && fs::path(c.fsi->file).is_relative())
    c.fsi->file = fs::absolute(file.parent_path() / c.fsi->file).lexically_normal().string();
  if (c.wheel_rail)
    for (std::string* f : {&c.wheel_rail->wheel_profile, &c.wheel_rail->rail_profile})
      if (!f->empty() && fs::path(*f).is_relative()) *f = fs::absolute(file.parent_path() / *f).lexically_normal().string();
  if (c.line && expandLine(tree, file, *c.line)) {
    // The sections came from a table: the case's rules that depend on them are checked again on
    // the expanded case (the table's own errors were reported at its cells).
    CaseConfig again;
    io::readConfig(io::ConfigTree::parse(io::writeConfig(c), file.string() + " (with " + c.line->sections_table_read + ")"), again);
    again.line->sections_table_read = c.line->sections_table_read;
    c = std::move(again);
  }
  if (c.line && !c.line->sections.empty()) deriveStructure(tree, file, c);
  return c;
}

int run(const RunOptions& o) {
  if (o.restart_checkpoint) {
    const fs::path cp = fs::absolute(*o.restart_checkpoint);
    const fs::path dir = cp.parent_path().parent_path();
    const std::string effective = readFile(effectiveCasePath(dir));
    CaseConfig cfg;
    io::readConfig(io::ConfigTree::parse(effective, effectiveCasePath(dir).string()), cfg);
    Run r(cfg, effective, dir, resolveThreads(o.threads, cfg), o.progress);
    return r.resume(cp);
  }
  // Everything that can be wrong with the input is found before anything is written.
  const CaseConfig cfg = loadCase(o.case_file, o.overrides);
  const std::string effective = io::writeConfig(cfg);
  const fs::path dir = o.output_dir.empty() ? fs::path("results") / cfg.info.name : o.output_dir;
  // Model-level checks (e.g. bearings vs piers) throw InputError while the simulation is built,
  // before the folder is touched; the run then uses this simulation.
  auto sim = std::make_unique<Simulation>(cfg, resolveThreads(o.threads, cfg));
  if (fs::exists(resultsPath(dir)) && !o.overwrite) {
    throw InputError(resultsPath(dir).string() + " exists: choose another folder with -o, add --overwrite, or continue it with 'hstsim restart " + dir.string() + "'");
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create " + dir.string() + ": " + ec.message());
  if (o.overwrite) {
    fs::remove(resultsPath(dir), ec);
    fs::remove_all(checkpointDir(dir), ec);
  }
  writeFileAtomically(effectiveCasePath(dir), effective);
  Run r(cfg, effective, dir, std::move(sim), o.progress);
  return r.start();
}

int restart(const fs::path& dir, int threads, bool progress) {
  const auto latest = io::CheckpointStore(checkpointDir(dir), 1 << 30).latest();
  if (!latest) {
    // A run stopped before its first checkpoint (killed early, a sweep's unfinished variant): the
    // folder's effective case starts it again from t0, unless the results say it completed.
    if (!fs::exists(effectiveCasePath(dir)))
      throw InputError(dir.string() + ": no checkpoint to continue from and no " + effectiveCasePath(dir).filename().string() +
                       " to start again from: not a run folder?");
    // A results file cut short by the kill is not complete: nothing in it is kept.
    if (runCompleted(dir)) throw InputError(resultsPath(dir).string() + ": the run completed; there is nothing to continue");
    const std::string effective = readFile(effectiveCasePath(dir));
    CaseConfig cfg;
    io::readConfig(io::ConfigTree::parse(effective, effectiveCasePath(dir).string()), cfg);
    std::fprintf(stderr, "hstsim: %s has no checkpoint yet: starting the run again from t0 with its effective case\n", dir.string().c_str());
    std::error_code ec;
    fs::remove(resultsPath(dir), ec);
    fs::remove_all(checkpointDir(dir), ec);
    Run r(cfg, effective, dir, resolveThreads(threads, cfg), progress);
    return r.start();
  }
  RunOptions o;
  o.restart_checkpoint = *latest;
  o.threads = threads;
  o.progress = progress;
  return run(o);
}

}  // namespace hstsim::app
