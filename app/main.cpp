// hstsim command line. Exit codes: 0 ok, 1 bad input, 2 solver failure, 3 I/O error,
// 130 interrupted (a checkpoint was written; continue with `hstsim restart DIR`).
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <H5public.h>
#include <klu.h>
#include <omp.h>
#include <sundials/sundials_version.h>
#include <yaml-cpp/yaml.h>

#include "app/cwc_command.hpp"
#include "app/report.hpp"
#include "app/runner.hpp"
#include "app/stability_command.hpp"
#include "app/sweep.hpp"
#include "app/wheelrail_command.hpp"
#include "hstsim/build_info.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "subsystems/bridge/viaduct.hpp"

using namespace hstsim;

namespace {

void printInfo() {
  char sundials[64] = "?";
  SUNDIALSGetVersion(sundials, sizeof sundials);
  unsigned maj = 0, min = 0, rel = 0;
  H5get_libversion(&maj, &min, &rel);
  std::printf("hstsim %s (git %s, %s build, %s%s)\n", build::kVersion, build::kGitRevision, build::kBuildType,
              build::kCompiler, build::kSanitized ? ", ASan+UBSan" : "");
  std::printf("  SUNDIALS     %s (IDA, ARKODE; KLU sparse direct solver, 64-bit indices)\n", sundials);
  std::printf("  SuiteSparse  KLU %d.%d.%d\n", KLU_MAIN_VERSION, KLU_SUB_VERSION, KLU_SUBSUB_VERSION);
  std::printf("  HDF5         %u.%u.%u (serial)\n", maj, min, rel);
  std::printf("  Eigen        %s\n", build::kEigenVersion);
  std::printf("  yaml-cpp     %s\n", build::kYamlCppVersion);
  std::printf("  CLI11        %s\n", CLI11_VERSION);
  std::printf("  nlohmann     %d.%d.%d\n", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
  std::printf("  OpenMP       %d, %d threads available\n", _OPENMP, omp_get_max_threads());
}

// `hstsim plot`: the figures are drawn by the Python package (python/hstsim, matplotlib); this
// runs `python3 -m hstsim.plot` in place of the process, with the package of this source tree
// on PYTHONPATH and this executable for the report. HSTSIM_PYTHON picks the interpreter
// (default /usr/bin/python3, Debian's, which has the packages install-deps.sh installs),
// HSTSIM_PYTHON_DIR the package's folder.
int plotRun(const std::string& run_dir, const std::vector<std::string>& what, const std::string& out) {
  namespace fs = std::filesystem;
  const char* py_env = std::getenv("HSTSIM_PYTHON");
  const std::string python = py_env ? py_env : fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const char* dir_env = std::getenv("HSTSIM_PYTHON_DIR");
  const fs::path package = dir_env ? fs::path(dir_env) : fs::path(HSTSIM_PYTHON_DIR);
  if (!fs::exists(package / "hstsim" / "plot.py"))
    throw InputError("plot: the Python package is not at " + package.string() + " (set HSTSIM_PYTHON_DIR to the folder holding hstsim/)");
  const char* old_path = std::getenv("PYTHONPATH");
  const std::string path = package.string() + (old_path && *old_path ? ":" + std::string(old_path) : "");
  setenv("PYTHONPATH", path.c_str(), 1);
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  std::vector<std::string> args = {python, "-m", "hstsim.plot", run_dir};
  if (!what.empty()) {
    args.push_back("--what");
    args.insert(args.end(), what.begin(), what.end());
  }
  if (!out.empty()) args.insert(args.end(), {"-o", out});
  if (!ec) args.insert(args.end(), {"--binary", self.string()});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  execvp(argv[0], argv.data());
  throw InputError("plot: cannot run " + python + " (" + std::strerror(errno) + "); set HSTSIM_PYTHON to a Python 3 with h5py, pandas and matplotlib");
}

}  // namespace

int main(int argc, char** argv) {
  // A fixed mmap threshold (glibc's start value, 128 KiB): glibc otherwise raises the threshold
  // to the size of each large block freed, so the factors and windows rebuilt at every sliding-
  // window shift come from the heap and fragment it — the peak memory of a 20 km track run grew
  // by 10 % (68.5 → 75.5 MiB). Fixed, large blocks are mapped and returned on free: the peak
  // stays flat in line length. Nothing allocates in the per-step loops, so the cost is a few
  // mmaps per shift.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  CLI::App cli{"hstsim — dynamics of the coupled train, track, bridge and catenary system"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", std::string("hstsim ") + build::kVersion);

  app::RunOptions run_opts;
  std::string restart_cp;
  auto* run = cli.add_subcommand("run", "Run a case");
  run->add_option("case", run_opts.case_file, "Case file (YAML); not needed with --restart");
  run->add_option("-o,--output", run_opts.output_dir, "Output folder (default results/<case name>)");
  run->add_option("--threads", run_opts.threads, "OpenMP threads (default: the case's simulation.threads)")->check(CLI::Range(1, 1024));
  run->add_option("--set", run_opts.overrides, "Override a case value: key.path=value (repeatable)");
  run->add_flag("--overwrite", run_opts.overwrite, "Replace the results already in the output folder");
  run->add_option("--restart", restart_cp, "Continue from this checkpoint file instead");
  bool quiet = false;
  run->add_flag("-q,--quiet", quiet, "No progress line");

  std::string validate_case;
  std::vector<std::string> validate_sets;
  auto* validate = cli.add_subcommand("validate", "Check a case and print the effective configuration");
  validate->add_option("case", validate_case, "Case file (YAML)")->required();
  validate->add_option("--set", validate_sets, "Override a case value: key.path=value (repeatable)");

  std::string restart_dir;
  int restart_threads = 0;
  auto* restart = cli.add_subcommand("restart", "Continue an interrupted run from its newest checkpoint");
  restart->add_option("dir", restart_dir, "Run folder (holds results.h5 and checkpoints/)")->required();
  restart->add_option("--threads", restart_threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  restart->add_flag("-q,--quiet", quiet, "No progress line");

  std::string report_file;
  bool report_json = false;
  auto* report = cli.add_subcommand("report", "Key results of a run");
  report->add_option("results", report_file, "results.h5 of a run (or its folder)")->required();
  report->add_flag("--json", report_json, "JSON output (keys in docs/report.md)");

  std::string modes_case;
  std::vector<std::string> modes_sets;
  int modes_count = 10;
  auto* modes = cli.add_subcommand("modes", "Lowest natural frequencies of the case's bridge model");
  modes->add_option("case", modes_case, "Case file (YAML)")->required();
  modes->add_option("-n,--count", modes_count, "Number of modes")->check(CLI::Range(1, 500));
  modes->add_option("--set", modes_sets, "Override a case value: key.path=value (repeatable)");

  app::StabilityOptions stab;
  std::vector<double> stab_speeds;
  auto* stability = cli.add_subcommand("stability", "Linear running stability of the case's car: least-damped lateral mode vs speed, linear critical speed");
  stability->add_option("case", stab.case_file, "Case file (YAML) with vehicle and wheel_rail sections")->required();
  stability->add_option("--set", stab.sets, "Override a case value: key.path=value (repeatable)");
  stability->add_option("--amplitude", stab.amplitudes, "Lateral amplitude(s) of the contact linearisation, m (equivalent conicity at it; default 0.003)");
  stability->add_option("--speeds", stab_speeds, "Speed scan LOW HIGH STEP, m/s (default 20 150 10)")->expected(3);
  stability->add_flag("--json", stab.json, "JSON output");

  auto* wheelrail = cli.add_subcommand("wheelrail", "Wheel–rail tools on a profile pair");
  wheelrail->require_subcommand(1);
  app::WheelRailGeometryOptions wr_geo;
  auto* wr_geometry = wheelrail->add_subcommand("geometry", "Contact-geometry table, Δr, contact-angle and conicity curves");
  auto addPair = [](CLI::App* c, app::WheelRailPairOptions& p) {
    c->add_option("--wheel", p.wheel, "Wheel profile (.prw or two columns y z in mm)")->required();
    c->add_option("--rail", p.rail, "Rail profile (.prr, an arc-and-line head such as cases/library/profiles/CHN60_arcs.txt, or two columns y z in mm)")->required();
    c->add_option("--cant", p.cant, "Rail inclination to apply, e.g. 0.025 for 1:40 (0: the profile is already canted)");
    c->add_option("--gauge", p.gauge, "Track gauge measured --gauge-depth below the rail top, m");
    c->add_option("--gauge-depth", p.gauge_depth, "Depth below the rail top where the gauge is measured, m (14 mm EN, 16 mm in China)");
    c->add_option("--flange-back", p.flange_back, "Flange-back distance, m");
    c->add_option("--radius", p.radius, "Nominal rolling radius, m");
  };
  addPair(wr_geometry, wr_geo.pair);
  wr_geometry->add_option("--ymax", wr_geo.y_max, "Table range ±ymax, m");
  wr_geometry->add_option("--step", wr_geo.step, "Table node spacing, m");
  wr_geometry->add_option("-o,--output", wr_geo.output, "HDF5 output file")->required();
  wr_geometry->add_option("--csv", wr_geo.csv, "Also write the Δr / contact-angle / roll curves as CSV");
  wr_geometry->add_flag("--json", wr_geo.json, "Summary as JSON");
  app::WheelRailContactOptions wr_con;
  auto* wr_contact = wheelrail->add_subcommand("contact", "Evaluate one wheelset state: patches, normal and creep forces");
  addPair(wr_contact, wr_con.pair);
  wr_contact->add_option("--y", wr_con.y, "Wheelset lateral displacement, m (+ to the left)");
  wr_contact->add_option("--yaw", wr_con.yaw, "Wheelset yaw angle, rad");
  wr_contact->add_option("--load", wr_con.load, "Vertical load per wheel, N");
  wr_contact->add_option("--load-right", wr_con.load_right, "Vertical load of the right wheel if different, N");
  wr_contact->add_option("--speed", wr_con.speed, "Rolling speed, m/s");
  wr_contact->add_option("--mu", wr_con.friction, "Friction coefficient (Polach uses its own parameter set)");
  wr_contact->add_option("--model", wr_con.model, "kalker, vermeulen-johnson, she, polach-dry, polach-wet, fastsim");
  wr_contact->add_option("--grid", wr_con.grid, "FASTSIM grid n x n");
  wr_contact->add_flag("--json", wr_con.json, "JSON output");

  auto* info = cli.add_subcommand("info", "Versions of hstsim and its dependencies");

  app::SweepOptions sweep_opts;
  bool sweep_quiet = false;
  auto* sweep = cli.add_subcommand("sweep", "Run a study: many variants of a case, resumable, on a pool of processes (and the ranks of mpirun)");
  sweep->add_option("study", sweep_opts.study_file, "Study file (YAML: study.case, set, matrix, variants, summary)")->required();
  sweep->add_option("-o,--output", sweep_opts.output_dir, "Output folder (default results/<study name>)");
  sweep->add_option("-j,--jobs", sweep_opts.jobs, "Variants run at once on this machine (default: cores / threads)")->check(CLI::Range(1, 4096));
  sweep->add_option("--threads", sweep_opts.threads, "OpenMP threads per variant (default 1)")->check(CLI::Range(1, 1024));
  sweep->add_flag("-q,--quiet", sweep_quiet, "No progress lines");
  sweep->add_flag("--check", sweep_opts.check_only, "Validate the study and every variant against the case; run nothing");

  std::string plot_run, plot_out;
  std::vector<std::string> plot_what;
  auto* plot = cli.add_subcommand("plot", "Standard figures of a run as PNG (the Python package python/hstsim)");
  plot->add_option("run", plot_run, "Run folder (or its results.h5)")->required();
  plot->add_option("--what", plot_what, "contact_force running_safety bridge track (default: all the run has)");
  plot->add_option("-o,--output", plot_out, "Folder for the PNGs (default RUN/figures)");

  app::CwcOptions cwc_opts;
  std::string cwc_method = "quasi-static";
  bool cwc_no_plot = false;
  auto* cwc = cli.add_subcommand("cwc", "EN 14067-6 characteristic wind curve of the case's cars: U_c per train speed and wind angle (bisection on the wind speed)");
  cwc->add_option("case", cwc_opts.case_file, "Case file (cars, wind, aerodynamics)")->required();
  cwc->add_option("--speeds", cwc_opts.speeds, "Train speeds, m/s (comma-separated)")->delimiter(',')->required();
  cwc->add_option("--wind-angles", cwc_opts.angles, "Wind directions beta_w, deg in [0, 360) (90 = from the left; default 90)")->delimiter(',');
  cwc->add_option("--method", cwc_method, "quasi-static (equilibrium under the mean wind), time-domain (full runs of the case's wind) or rigid (closed form)")
      ->check(CLI::IsMember({"quasi-static", "time-domain", "rigid"}));
  cwc->add_option("-j,--jobs", cwc_opts.jobs, "Points computed at once (processes; default: the cores)")->check(CLI::Range(1, 4096));
  cwc->add_option("-o,--output", cwc_opts.output_dir, "Output folder (default results/<case>_cwc)");
  cwc->add_option("--set", cwc_opts.overrides, "Override a case key: key.path=value (repeatable)");
  cwc->add_option("--tolerance", cwc_opts.settings.tolerance, "Bisection tolerance on the wind speed, m/s (default 0.1)")->check(CLI::PositiveNumber);
  cwc->add_option("--criterion", cwc_opts.settings.criterion, "Wheel-unloading criterion dQ/Q0 (default 0.9)")->check(CLI::PositiveNumber);
  cwc->add_option("--ramp", cwc_opts.settings.ramp, "quasi-static: load fade-in, s (default 5)")->check(CLI::NonNegativeNumber);
  cwc->add_option("--duration", cwc_opts.settings.duration, "quasi-static: run length, s (default 7)")->check(CLI::PositiveNumber);
  cwc->add_option("--window", cwc_opts.settings.window, "quasi-static: averaging window at the end, s (default 1)")->check(CLI::PositiveNumber);
  cwc->add_flag("--no-plot", cwc_no_plot, "Write no PNG");

  std::string schema_out;
  auto* schema = cli.add_subcommand("schema", "Print the case-file reference (Markdown)");
  (void)schema;

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : static_cast<int>(ExitCode::kBadInput);
  }

  try {
    if (*run) {
      run_opts.progress = !quiet;
      if (!restart_cp.empty()) {
        run_opts.restart_checkpoint = restart_cp;
      } else if (run_opts.case_file.empty()) {
        throw InputError("run: give a case file (or --restart CHECKPOINT)");
      }
      return app::run(run_opts);
    }
    if (*validate) {
      const app::CaseConfig c = app::loadCase(validate_case, validate_sets);
      std::cout << io::writeConfig(c);
      std::fprintf(stderr, "%s: valid\n", validate_case.c_str());
      return 0;
    }
    if (*restart) return app::restart(restart_dir, restart_threads, !quiet);
    if (*plot) return plotRun(plot_run, plot_what, plot_out);
    if (*cwc) {
      cwc_opts.settings.method = cwc_method == "time-domain" ? app::CwcMethod::kTimeDomain : cwc_method == "rigid" ? app::CwcMethod::kRigid : app::CwcMethod::kQuasiStatic;
      if (cwc_opts.settings.window >= cwc_opts.settings.duration) throw InputError("cwc: --window must be shorter than --duration");
      const int code = app::cwc(cwc_opts);
      if (code != 0 || cwc_no_plot) return code;
      const app::CaseConfig c = app::loadCase(cwc_opts.case_file, cwc_opts.overrides);
      const std::string dir = cwc_opts.output_dir.empty() ? (std::filesystem::path("results") / (c.info.name + "_cwc")).string() : cwc_opts.output_dir.string();
      return plotRun(dir, {}, "");
    }
    if (*sweep) {
      sweep_opts.progress = !sweep_quiet;
      return app::sweep(sweep_opts);
    }
    if (*report) {
      std::filesystem::path p = report_file;
      if (std::filesystem::is_directory(p)) p = app::resultsPath(p);
      const auto j = app::buildReport(p);
      if (report_json) {
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << app::formatReport(j);
      }
      return 0;
    }
    if (*modes) {
      const app::CaseConfig c = app::loadCase(modes_case, modes_sets);
      if (!c.bridge) throw InputError(modes_case + ": the case has no bridge section (hstsim modes lists the bridge's modes)");
      const bridge::ViaductModel model(*c.bridge);
      const Modes m = model.modes(std::min<int>(modes_count, static_cast<int>(model.dofCount())));
      std::printf("%d lowest modes of the bridge (%lld DOFs):\n  mode   frequency [Hz]   dominant motion\n",
                  static_cast<int>(m.omega.size()), static_cast<long long>(model.dofCount()));
      for (Index i = 0; i < m.omega.size(); ++i) {
        std::printf("  %4lld   %14.4f   %s\n", static_cast<long long>(i + 1), m.frequencyHz()(i),
                    model.dominantMotion(m.shapes.col(i)).c_str());
      }
      return 0;
    }
    if (*stability) {
      if (stab_speeds.size() == 3) {
        stab.v_low = stab_speeds[0];
        stab.v_high = stab_speeds[1];
        stab.v_step = stab_speeds[2];
      }
      return app::linearStabilityCommand(stab);
    }
    if (*wr_geometry) return app::wheelRailGeometry(wr_geo);
    if (*wr_contact) return app::wheelRailContact(wr_con);
    if (*info) {
      printInfo();
      return 0;
    }
    if (*schema) {
      std::cout << io::documentSchema(app::CaseConfig{}, "");
      return 0;
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "hstsim: error: %s\n", e.what());
    return static_cast<int>(e.exitCode());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hstsim: internal error: %s\n", e.what());
    return static_cast<int>(ExitCode::kSolverFailure);
  }
  return 0;
}
