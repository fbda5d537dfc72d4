#include "model/vehicle/vehicle_options.hpp"

#include <sstream>

namespace railvv::vehicle {

double VehicleOptions::carbody_mass_kg(double gravity_m_s2) const {
  return 4.0 * axle_load_N / gravity_m_s2 - 4.0 * wheelset_mass_kg - 2.0 * bogie_mass_kg;
}

std::string VehicleOptions::summary() const {
  std::ostringstream s;
  s << "vehicle: wheelset " << wheelset << " drives the flexible model; masses wheelset " << wheelset_mass_kg
    << " kg (spin inertia " << wheelset_spin_inertia_kg_m2 << " kg m^2), bogie " << bogie_mass_kg << " kg, carbody "
    << carbody_mass_kg(9.81) << " kg (axle load " << axle_load_N << " N); wheelbase " << 2.0 * half_wheelbase_m
    << " m, bogie pivots " << 2.0 * half_bogie_distance_m << " m apart, springs at +-" << axle_box_y_m << " m (primary) and +-"
    << secondary_y_m << " m (secondary); heights carbody " << carbody_cg_height_m << " m, bogie " << bogie_cg_height_m
    << " m, secondary " << secondary_height_m << " m; primary per box k x/y/z " << primary.longitudinal_N_per_m << "/"
    << primary.lateral_N_per_m << "/" << primary.vertical_N_per_m << " N/m, secondary per spring " << secondary.longitudinal_N_per_m
    << "/" << secondary.lateral_N_per_m << "/" << secondary.vertical_N_per_m << " N/m, added yaw stiffness "
    << secondary_yaw_stiffness_Nm_per_rad << " N m/rad";
  return s.str();
}

}  // namespace railvv::vehicle
