#pragma once
// Key results of a run, read back from its results file (`hstsim report`). JSON keys are
// documented in docs/report.md; later subsystems add their own sections.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace hstsim::app {

nlohmann::json buildReport(const std::filesystem::path& results);
std::string formatReport(const nlohmann::json& report);  // the human-readable table

// Zero-phase low-pass (2nd-order Butterworth run forward and backward, so 4th-order
// magnitude and no phase shift), as EN 1990 A2.4.4.2.1 asks for deck accelerations.
std::vector<double> zeroPhaseLowPass(const std::vector<double>& x, double sample_rate_hz, double cutoff_hz);

}  // namespace hstsim::app
