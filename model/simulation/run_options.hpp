// The options of a coupled run that belong to no single part: speed and time base ([run]), the
// primary suspension of Table 1 ([primary_suspension]) and the boundary conditions of Section 2.2
// at the two axle-box seats ([boundary]).
//
//   RunOptions run;  run.speed_m_s = 150.0 / 3.6;  run.duration_s = 0.2;
//   BoundaryConditions bc;  bc.outer_vertical_N = 55e3;   // from `railvv calibrate boundary`
//
// Seat forces are those the primary suspension exerts on the wheelset, in the trajectory frame:
// vertical positive downwards (the load the axle box carries), lateral positive towards the
// outside of the curve (+Y_T), shared equally by the two seats. The longitudinal offsets are the
// bogie's displacements along X_T at the two seats, to which the longitudinal spring-dampers of
// Table 1 connect (Section 2.2: this sets the steady yaw and the longitudinal creep forces).
#pragma once

#include <array>
#include <optional>
#include <utility>
#include <string>

#include "model/parsing/name_table.hpp"

namespace railvv::simulation {

// How a run is integrated: "fast" (the default), the equations integrated from their structure
// (FastIntegrator: exact modal steps, Bloch supports, implicit contact), or "reference", the same
// substructured equations with explicit central differences (CentralDifference), paper-faithful
// and about 40 times slower; `verification/simulation/fast-path-agreement` holds the two together
// (docs/modelling.md#fast-path).
enum class Integrator { reference, fast };
inline constexpr parsing::NameTable<Integrator, 2> kIntegratorNames{
    {{Integrator::reference, "reference"}, {Integrator::fast, "fast"}}};
const char* to_string(Integrator i);

struct RunOptions {
  double speed_m_s = 150.0 / 3.6;     // the paper's 150 km/h
  double duration_s = 0.2;
  std::optional<double> time_step_s;  // empty: a safe fraction of the stability limit
  double output_step_s = 1e-4;        // 10 kHz output
  double start_position_m = 0.0;      // centre-line position of the wheelset at t = 0
  Integrator integrator = Integrator::fast;
  std::string summary() const;
};

// Table 1, per axle box.
struct PrimarySuspension {
  double longitudinal_stiffness_N_per_m = 7.5e6;
  double lateral_stiffness_N_per_m = 7.1e6;
  double vertical_stiffness_N_per_m = 0.81e6;
  double longitudinal_damping_Ns_per_m = 100e3;
  double lateral_damping_Ns_per_m = 100e3;
  double vertical_damping_Ns_per_m = 30e3;
  std::string summary() const;
};

// Where the seat forces come from ([boundary] source;
// docs/modelling.md#boundary-conditions-at-the-suspension-seats):
//   vehicle  the steady curving of the whole rigid vehicle (model/vehicle/steady_curving.hpp) on
//            the deck's own curve, cant, speed, friction and profiles, at [vehicle] wheelset:
//            CoupledModel::build computes them; the deck gives no forces. The default.
//   table2   forces fitted to the paper's Table 2 by `railvv calibrate boundary` (Ceres), written
//            into the deck and checked by validation/coupled/calibration: the paper's curve only.
//   given    the deck's own numbers (deck value "explicit"). Where a seat force is not given,
//            each seat carries half of the axle load less the wheelset's weight (a balanced
//            start; see Scenario::resolved_boundary).
enum class BoundarySource { vehicle, table2, given };
inline constexpr std::array<std::pair<BoundarySource, const char*>, 3> kBoundarySourceNames{
    {{BoundarySource::vehicle, "vehicle"}, {BoundarySource::table2, "table2"}, {BoundarySource::given, "explicit"}}};
const char* to_string(BoundarySource s);  // the deck's words, kBoundarySourceNames

// Section 2.2.
struct BoundaryConditions {
  // The deck reader's default is vehicle where [boundary] gives no numbers (this, where it does).
  BoundarySource source = BoundarySource::given;
  std::optional<double> outer_vertical_N;
  std::optional<double> inner_vertical_N;
  double lateral_N = 0.0;
  double outer_longitudinal_offset_m = 0.0;
  double inner_longitudinal_offset_m = 0.0;
  // A deck's source = "table2" whose overrides change an input of the boundary (the key named
  // here) runs on the vehicle instead (model/deck/scenario_deck.hpp); "" otherwise.
  std::string replaced_table2_because;
  std::string summary() const;
};

}  // namespace railvv::simulation
