// `railvv curving DECK.toml [--radius R1:R2:N | --speed V1:V2:N] --out DIR`: the rigid vehicle's
// steady curving (model/vehicle/steady_curving.hpp) on the deck's profiles, friction and
// [vehicle], at the deck's running condition or over a sweep of it:
//   --radius R1:R2:N   N radii from R1 to R2 m, evenly spaced in curvature 1/R (the deck's cant
//                      and speed kept); N = 1: R1 alone
//   --speed V1:V2:N    N speeds from V1 to V2 km/h, evenly spaced (the deck's curve kept)
// Writes
//   DIR/curving.csv   one row per point, wheelset (1-4) and wheel (outer, inner): the running
//                     condition, the wheelset's lateral displacement and angle of attack, the
//                     wheel's forces on the rail (signs of model/geometry/frame.hpp), the
//                     creepages of its primary contact point (the point in contact carrying the
//                     largest normal force), Y/Q against Nadal's limit, T gamma, the number of
//                     the continuation's jumps to another branch (SteadyCurving::jumps), and a
//                     status: "ok", or why the point has no equilibrium (its result cells then
//                     empty; a tangent deck's radius cell is empty too)
//   DIR/angle_of_attack.png|svg, wheelset1_lateral_force, wheelset1_vertical_force: against 1/R
//                     (or against the speed for --speed)
// and prints each point's wheelset 1 forces and Y/Q with the solve's steps and iterations.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "bench/number_format.hpp"
#include "harness/commands.hpp"
#include "harness/exit_codes.hpp"
#include "model/contact/contact_forces.hpp"
#include "model/deck/deck.hpp"
#include "model/deck/scenario_deck.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/input_error.hpp"
#include "model/parsing/parse_number.hpp"
#include "model/simulation/vehicle_boundary.hpp"
#include "model/vehicle/deck_vehicle.hpp"
#include "model/vehicle/steady_curving.hpp"
#include "reports/plot.hpp"

namespace railvv::harness {

namespace {

using geometry::Side;

struct CurvingArgs {
  std::string deck;
  std::optional<std::string> radius;  // R1:R2:N; absent: the deck's radius
  std::optional<std::string> speed;   // V1:V2:N; absent: the deck's speed
  std::string out;
};

enum class Sweep { none, radius, speed };

struct SweepRange {
  double from = 0.0;
  double to = 0.0;
  int points = 1;
};

// A sweep option: its name, the form of its argument and what its two ends are.
struct RangeOption {
  const char* name;
  const char* form;
  const char* ends;
  const char* example;
};
constexpr RangeOption kRadiusOption{"--radius", "R1:R2:N", "radii in m", "3000:1000:5"};
constexpr RangeOption kSpeedOption{"--speed", "V1:V2:N", "speeds in km/h", "100:200:5"};

SweepRange parse_range(const RangeOption& option, const std::string& text) {
  const std::string expected = std::string(option.name) + " '" + text + "': expected " + option.form + ", two positive " +
                               option.ends + " and a whole number N >= 1 of points (e.g. " + option.name + " " +
                               option.example + ")";
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (parts.size() != 3 || text.back() == ':') throw UsageError(expected);
  const std::optional<double> from = parsing::parse_finite(parts[0]), to = parsing::parse_finite(parts[1]);
  int n = 0;
  const char* end = parts[2].data() + parts[2].size();
  const auto [used, ec] = std::from_chars(parts[2].data(), end, n);
  if (!from || !to || ec != std::errc() || used != end) throw UsageError(expected);
  if (!(*from > 0.0) || !(*to > 0.0)) throw UsageError(expected + "; got a non-positive end");
  if (n < 1) throw UsageError(expected + "; got N = " + parts[2]);
  return {*from, *to, n};
}

// The deck's scenario at each point of the sweep: only its radius or its speed changes, so that
// simulation::curving_conditions maps every point as it maps the deck.
std::vector<simulation::Scenario> sweep_points(const simulation::Scenario& deck, Sweep sweep, const SweepRange& range) {
  if (sweep == Sweep::none) return {deck};
  std::vector<simulation::Scenario> points;
  for (int k = 0; k < range.points; ++k) {
    const double u = range.points == 1 ? 0.0 : static_cast<double>(k) / (range.points - 1);
    simulation::Scenario s = deck;
    if (sweep == Sweep::radius) {
      const double curvature_1_per_m = 1.0 / range.from + u * (1.0 / range.to - 1.0 / range.from);
      s.curve.radius_m = 1.0 / curvature_1_per_m;
    } else {
      s.run.speed_m_s = (range.from + u * (range.to - range.from)) / 3.6;
    }
    points.push_back(std::move(s));
  }
  return points;
}

struct CurvingPoint {
  simulation::Scenario scenario;
  vehicle::CurvingConditions conditions;
  std::optional<vehicle::SteadyCurving> curving;  // empty: no equilibrium
  std::string status = "ok";
};

// The deck's vehicle on its contact table, built once for all its points.
std::unique_ptr<vehicle::DeckVehicle> build_vehicle(const simulation::Scenario& s) {
  try {
    return std::make_unique<vehicle::DeckVehicle>(s.vehicle, s.contact);
  } catch (const std::exception& e) {  // the table's and the vehicle's own messages, which name no deck
    throw InputError(s.deck_name + ": " + e.what());
  }
}

// The point whose forces and creepages a wheel's row reports: the one in contact carrying the
// largest normal force; -1 when none is.
int loaded_point(const contact::WheelForces& f) {
  int primary = -1;
  for (int i = 0; i < contact::kMaxContactPoints; ++i) {
    if (f.points[i].in_contact && (primary < 0 || f.points[i].normal_N > f.points[primary].normal_N)) primary = i;
  }
  return primary;
}

// A cell's number; a value that is none (the CSV's readers would take "nan" for data) leaves it empty.
std::string number(double v) { return std::isfinite(v) ? format_number(v, 10) : std::string(); }

constexpr const char* kColumns =
    "radius_m,curvature_1_per_m,speed_kmh,cant_m,wheelset,wheel,lateral_displacement_m,angle_of_attack_rad,vertical_N,"
    "lateral_N,longitudinal_N,longitudinal_creepage,lateral_creepage,spin_creepage_1_per_m,points_in_contact,"
    "largest_contact_angle_rad,y_over_q,nadal_limit,flange_climb,t_gamma_N,branch_jumps,status";
constexpr int kResultColumns = 15;  // from lateral_displacement_m to branch_jumps

std::vector<std::string> result_cells(const vehicle::SteadyCurving& c, int wheelset, Side side) {
  const vehicle::WheelsetCurving& ws = c.state.wheelsets[wheelset];
  const vehicle::WheelCurving& w = ws.wheels[geometry::index(side)];
  contact::Creepage creepage;
  if (const int i = loaded_point(w.forces); i >= 0) creepage = w.forces.points[i].creepage;
  return {number(ws.lateral_m), number(ws.angle_of_attack_rad), number(w.forces.vertical_N), number(w.forces.lateral_N),
          number(w.forces.longitudinal_N), number(creepage.longitudinal), number(creepage.lateral), number(creepage.spin_per_m),
          std::to_string(w.points_in_contact), number(w.largest_contact_angle_rad), number(w.y_over_q), number(w.nadal_limit),
          w.climbs_flange() ? "true" : "false", number(w.t_gamma_N), std::to_string(c.jumps.size())};
}

void write_csv(const std::vector<CurvingPoint>& points, const std::filesystem::path& file) {
  io::AtomicFile out(file);
  out.stream() << kColumns << "\n";
  for (const CurvingPoint& p : points) {
    // A tangent deck has no radius: its cell is empty rather than infinite.
    const std::string radius = p.scenario.curve.tangent() ? "" : number(*p.scenario.curve.radius_m);
    const std::string condition = radius + "," + number(p.conditions.curvature_1_per_m) + "," +
                                  number(p.scenario.run.speed_m_s * 3.6) + "," + number(p.scenario.curve.cant_m);
    for (int w = 0; w < vehicle::kWheelsets; ++w) {
      for (Side side : geometry::kSides) {
        const std::vector<std::string> cells = p.curving ? result_cells(*p.curving, w, side) : std::vector<std::string>(kResultColumns);
        out.stream() << condition << "," << w + 1 << "," << geometry::name(side);
        for (const std::string& c : cells) out.stream() << "," << c;
        out.stream() << "," << csv_field(p.status) << "\n";
      }
    }
  }
  out.commit();
}

// Where a point sits on the figures' x axis: its curvature, or its speed for a speed sweep.
double abscissa(const CurvingPoint& p, Sweep sweep) {
  return sweep == Sweep::speed ? p.scenario.run.speed_m_s * 3.6 : p.conditions.curvature_1_per_m;
}

Figure curving_figure(Sweep sweep, const std::string& name, const std::string& title, const std::string& y_label) {
  Figure f;
  f.name = name;
  f.title = title;
  f.x_label = sweep == Sweep::speed ? "speed [km/h]" : "curvature 1/R [1/m]";
  f.y_label = y_label;
  return f;
}

// What a series draws of a point's state, for one wheelset (0-based) and wheel.
using StateValue = double (*)(const vehicle::VehicleState&, int wheelset, Side side);

// One series over the points that have an equilibrium (the others leave a gap).
Series series_of(const std::vector<CurvingPoint>& points, Sweep sweep, const std::string& label, StateValue value,
                 int wheelset, Side side) {
  Series s;
  s.label = label;
  s.style = Series::Style::linespoints;
  for (const CurvingPoint& p : points) {
    if (!p.curving) continue;
    s.x.push_back(abscissa(p, sweep));
    s.y.push_back(value(p.curving->state, wheelset, side));
  }
  return s;
}

double angle_of_attack_mrad(const vehicle::VehicleState& s, int w, Side) { return s.wheelsets[w].angle_of_attack_rad * 1e3; }
double lateral_kN(const vehicle::VehicleState& s, int w, Side side) {
  return s.wheelsets[w].wheels[geometry::index(side)].forces.lateral_N * 1e-3;
}
double vertical_kN(const vehicle::VehicleState& s, int w, Side side) {
  return s.wheelsets[w].wheels[geometry::index(side)].forces.vertical_N * 1e-3;
}

std::vector<Figure> curving_figures(const std::vector<CurvingPoint>& points, Sweep sweep, const std::string& where) {
  Figure attack = curving_figure(sweep, "angle_of_attack", "Angle of attack of each wheelset, " + where, "angle of attack [mrad]");
  for (int w = 0; w < vehicle::kWheelsets; ++w) {
    attack.series.push_back(series_of(points, sweep, "wheelset " + std::to_string(w + 1), angle_of_attack_mrad, w, Side::outer));
  }
  std::vector<Figure> figures{attack};
  struct Component {
    std::string name;
    StateValue value;
  };
  for (const Component& c : {Component{"lateral", lateral_kN}, Component{"vertical", vertical_kN}}) {
    Figure f = curving_figure(sweep, "wheelset1_" + c.name + "_force", "Wheelset 1 " + c.name + " wheel-rail forces, " + where,
                              c.name + " force of the wheel on the rail [kN]");
    for (Side side : geometry::kSides) {
      f.series.push_back(series_of(points, sweep, std::string(geometry::name(side)) + " wheel", c.value, 0, side));
    }
    figures.push_back(std::move(f));
  }
  return figures;
}

std::string curve_text(const simulation::Scenario& s) {
  return (s.curve.tangent() ? std::string("tangent track") : "R " + format_number(*s.curve.radius_m) + " m") + ", cant " +
         format_number(s.curve.cant_m * 1e3) + " mm";
}

std::string speed_text(const simulation::Scenario& s) { return format_number(s.run.speed_m_s * 3.6) + " km/h"; }

// What the figures' points share (the curve of a speed sweep, else the cant and the speed), and
// how many points the figures leave out for want of an equilibrium, so that a gap reads as one.
std::string figure_condition(const simulation::Scenario& deck, Sweep sweep, std::size_t failed, std::size_t points) {
  std::string s = sweep == Sweep::speed ? curve_text(deck) : "cant " + format_number(deck.curve.cant_m * 1e3) + " mm, " + speed_text(deck);
  if (failed > 0) s += " (" + std::to_string(failed) + " of " + std::to_string(points) + " points without equilibrium)";
  return s;
}

std::string point_summary(const CurvingPoint& p) {
  std::ostringstream s;
  s << curve_text(p.scenario) << ", " << speed_text(p.scenario) << ": ";
  if (!p.curving) return s.str() + p.status;
  s << p.curving->continuation_steps << " steps, " << p.curving->iterations << " iterations";
  // A result on another branch than tangent track's reads differently: say where it jumped.
  for (const vehicle::SteadyCurving::Jump& j : p.curving->jumps) {
    s << ", jumped " << format_number(j.lateral_m * 1e3, 3) << " mm at 1/R " << format_number(j.curvature_1_per_m, 4) << " 1/m";
  }
  s << "; wheelset 1";
  for (Side side : geometry::kSides) {
    const vehicle::WheelCurving& w = p.curving->state.wheelsets[0].wheels[geometry::index(side)];
    s << (side == Side::outer ? " " : ", ") << geometry::name(side) << " Q " << format_number(w.forces.vertical_N * 1e-3, 4)
      << " kN Y " << format_number(w.forces.lateral_N * 1e-3, 4) << " kN X " << format_number(w.forces.longitudinal_N * 1e-3, 4)
      << " kN Y/Q " << format_number(w.y_over_q, 3) << (w.climbs_flange() ? " (flange climb)" : "");
  }
  return s.str();
}

CurvingPoint solve_point(const vehicle::DeckVehicle& v, const simulation::Scenario& s) {
  CurvingPoint p{s, simulation::curving_conditions(s), std::nullopt};
  try {
    p.curving = vehicle::solve_steady_curving(v.model, p.conditions);
  } catch (const vehicle::CurvingError& e) {
    p.status = e.what();
  }
  return p;
}

void run_curving(const CurvingArgs& a) {
  if (a.radius && a.speed) {
    throw UsageError("--radius and --speed: give one of them (a sweep varies either the radius or the speed)");
  }
  const Sweep sweep = a.radius ? Sweep::radius : a.speed ? Sweep::speed : Sweep::none;
  const SweepRange range = a.radius ? parse_range(kRadiusOption, *a.radius) : a.speed ? parse_range(kSpeedOption, *a.speed) : SweepRange{};
  const simulation::Scenario deck = deck::read_scenario(deck::Deck::load(a.deck));
  const std::unique_ptr<vehicle::DeckVehicle> vehicle = build_vehicle(deck);
  std::vector<CurvingPoint> points;
  for (const simulation::Scenario& s : sweep_points(deck, sweep, range)) {
    points.push_back(solve_point(*vehicle, s));
    std::cout << point_summary(points.back()) << "\n" << std::flush;
  }
  const std::filesystem::path out(a.out);
  if (std::error_code e; !std::filesystem::create_directories(out, e) && e) {
    throw InputError("--out " + out.string() + ": cannot create the output folder (" + e.message() + ")");
  }
  write_csv(points, out / "curving.csv");
  std::size_t failed = 0;
  for (const CurvingPoint& p : points) failed += !p.curving;
  for (const Figure& f : curving_figures(points, sweep, figure_condition(deck, sweep, failed, points.size()))) {
    reports::plot_figure(f, out);
  }
  std::cout << "wrote " << (out / "curving.csv").string() << " (" << points.size() << " points, " << failed
            << " without equilibrium) and its figures\n";
}

}  // namespace

void add_curving_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("curving", "Steady curving of the deck's rigid vehicle, at its running condition or over radii or speeds");
  auto a = std::make_shared<CurvingArgs>();
  cmd->add_option("deck", a->deck, "Run deck (TOML)")->required();
  cmd->add_option(kRadiusOption.name, a->radius, "R1:R2:N: N radii from R1 to R2 m, evenly in 1/R (the deck's cant and speed kept)");
  cmd->add_option(kSpeedOption.name, a->speed, "V1:V2:N: N speeds from V1 to V2 km/h, evenly (the deck's curve kept)");
  cmd->add_option("--out", a->out, "Output directory")->required();
  cmd->callback([a] { run_curving(*a); });
}

}  // namespace railvv::harness
