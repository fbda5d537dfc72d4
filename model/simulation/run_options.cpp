#include "model/simulation/run_options.hpp"

#include <sstream>

namespace railvv::simulation {

const char* to_string(Integrator i) { return parsing::name_of(kIntegratorNames, i); }

std::string RunOptions::summary() const {
  std::ostringstream s;
  s << "V " << speed_m_s << " m/s (" << speed_m_s * 3.6 << " km/h), " << duration_s << " s, time step "
    << (time_step_s ? std::to_string(*time_step_s) + " s" : std::string("automatic")) << ", output every "
    << output_step_s << " s, start at " << start_position_m << " m, " << to_string(integrator) << " integrator";
  return s.str();
}

std::string PrimarySuspension::summary() const {
  std::ostringstream s;
  s << "primary suspension per axle box: k x/y/z " << longitudinal_stiffness_N_per_m << "/" << lateral_stiffness_N_per_m
    << "/" << vertical_stiffness_N_per_m << " N/m, c x/y/z " << longitudinal_damping_Ns_per_m << "/"
    << lateral_damping_Ns_per_m << "/" << vertical_damping_Ns_per_m << " Ns/m";
  return s.str();
}

const char* to_string(BoundarySource s) {
  for (const auto& [value, name] : kBoundarySourceNames)
    if (value == s) return name;
  return "?";
}

std::string BoundaryConditions::summary() const {
  std::ostringstream s;
  auto force = [](const std::optional<double>& f) { return f ? std::to_string(*f) + " N" : std::string("default"); };
  s << "boundary (" << to_string(source)
    << (replaced_table2_because.empty() ? std::string() : ", in place of table2: " + replaced_table2_because + " is overridden")
    << "): vertical outer " << force(outer_vertical_N) << ", inner " << force(inner_vertical_N) << ", lateral "
    << lateral_N << " N, bogie offsets outer " << outer_longitudinal_offset_m << " m, inner "
    << inner_longitudinal_offset_m << " m";
  return s.str();
}

}  // namespace railvv::simulation
