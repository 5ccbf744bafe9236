#pragma once
// The 2×25 kV AT traction network along the line (README.md): per track the reduced C–R–F
// circuit as multiconductor series sections between consecutive points (posts and pantographs),
// substations (grid + transformer with 2×27.5 kV secondaries, midpoint to the rails), ATs
// (leakage z_g in the neutral, magnetising z_m across C–F), paralleling and sectioning posts,
// neutral sections, rail leakage to earth; the trains' pantographs are load ports inserted at
// their chainage at every solve.
#include <string>
#include <vector>

#include "subsystems/power_supply/load_model.hpp"
#include "subsystems/power_supply/phasor_network.hpp"
#include "subsystems/power_supply/power_supply_config.hpp"

namespace hstsim::power_supply {

// One pantograph of a train seen by the network.
struct PantographInput {
  std::string name;   // "train/1" for messages and outputs
  int track = 0;
  double chainage = 0.0;  // m
  PantographLoad load;
};

struct NetworkLosses {
  double sections = 0, autotransformers = 0, earthing = 0, substations = 0;  // W
};

class TractionNetwork {
 public:
  explicit TractionNetwork(const PowerSupplyConfig& config);

  // The pantographs (fixed count; their chainages, powers and collection change per solve).
  void setPantographs(std::vector<PantographInput> pantographs);
  std::vector<PantographInput>& pantographs() { return pantographs_; }
  const std::vector<PantographInput>& pantographs() const { return pantographs_; }

  // Assembles and solves at time t (for messages). `fresh` forces a full factorisation (segment
  // starts, so that a restarted run takes the same arithmetic). Throws SolverError when the
  // load flow does not converge or a collecting pantograph is outside the fed line or in a
  // neutral section. Commits the limiter states.
  void solve(double t, bool fresh, const std::string& subsystem = "power_supply");

  // Results of the last solve.
  Complex pantographVoltage(std::size_t k) const;  // U = V_C − V_R (0 outside the line)
  Complex pantographCurrent(std::size_t k) const;  // drawn from C into R
  Complex railPotential(std::size_t k) const;
  double limitationFraction(std::size_t k) const;
  std::size_t substationCount() const { return config_.substations.size(); }
  Complex substationPower(std::size_t s) const;            // delivered at the terminals
  Complex substationContactCurrent(std::size_t s) const;   // out of the C terminal
  Complex substationFeederCurrent(std::size_t s) const;    // into the F terminal
  std::size_t autotransformerCount() const { return config_.autotransformers.size(); }
  Complex autotransformerCurrent(std::size_t a) const;     // from the rails into the ATs' neutrals, all tracks
  // Current in conductor c (0 C, 1 R, 2 F) of track t in the section that contains chainage x
  // (from lower to higher chainage); x must not be a node's chainage.
  Complex conductorCurrent(int track, int conductor, double x) const;
  NetworkLosses losses() const;
  const ComplexMatrix& lineImpedance() const { return z_; }  // Ω/km, 3T × 3T
  const PhasorNetwork& network() const { return net_; }
  int lastIterations() const { return last_iterations_; }
  const PowerSupplyConfig& config() const { return config_; }
  // Whether chainage x lies inside a neutral section.
  bool inNeutralSection(double x) const;

 private:
  // Posts merged by chainage (built once): the line's ends, substations, AT posts,
  // paralleling posts (tracks tied) and splits (open sectioning posts, neutral sections).
  struct FixedStation {
    double x = 0;
    bool tied = false, split = false;
    std::vector<int> substations, autotransformers;
  };
  struct Station {
    double x = 0;
    int fixed = -1;  // index into fixed_, −1: pantographs only
    int left = 0, right = 0;  // first index into nodes_ of the left and right node sets (3T each)
  };
  void buildStations();
  int node(const Station& s, bool right, int track, int conductor) const {
    return nodes_[static_cast<std::size_t>((right ? s.right : s.left) + 3 * track + conductor)];
  }
  void assemble(bool fresh);

  PowerSupplyConfig config_;
  int tracks_ = 1;
  ComplexMatrix z_, zinv_;
  LoadModelEvaluator loads_;
  std::vector<FixedStation> fixed_;
  std::vector<PantographInput> pantographs_;
  std::vector<std::size_t> order_;       // pantographs by chainage
  std::vector<Station> stations_;
  std::vector<int> nodes_;
  std::vector<int> pantograph_station_, pantograph_port_, port_owner_;
  std::vector<char> pantograph_right_;
  std::vector<int> substation_station_, at_station_, ss_port_;
  int node_count_ = 0;
  PhasorNetwork net_;
  ComplexMatrix section_, at_block_, ss_block_;
  std::vector<int> section_nodes_;
  std::vector<ComplexMatrix> ss_yport_;
  std::vector<Complex> ss_e_;
  int last_iterations_ = 0;
};

}  // namespace hstsim::power_supply
