#include "model/excitation/excitation.hpp"

#include <sstream>

namespace railvv::excitation {

std::string ExcitationOptions::summary() const {
  std::ostringstream s;
  switch (kind) {
    case ExcitationKind::none: s << "no excitation"; break;
    case ExcitationKind::corrugation:
      s << "harmonic corrugation: wavelength " << wavelength_m * 1e3 << " mm, amplitude " << amplitude_m * 1e6
        << " um, phases outer " << outer_phase_rad << " / inner " << inner_phase_rad << " rad";
      break;
    case ExcitationKind::random:
      s << "random roughness from " << (spectrum_file.empty() ? profile_file : spectrum_file).string() << ", "
        << random.summary();
      break;
    case ExcitationKind::wheel_flat:
      s << "rounded wheel flat " << flat_length_m * 1e3 << " mm, centre at " << flat_angle_rad << " rad"
        << (flat_form == FlatForm::rolling_drop ? ", its rolling drop" : "");
      break;
  }
  if (!wheel_spectrum_file.empty()) s << "; wheel roughness from " << wheel_spectrum_file.string();
  return s.str();
}

double Excitation::rail_height_m(geometry::Side rail, double x) const { return rail_profile(rail).height_m(x); }
double Excitation::rail_slope(geometry::Side rail, double x) const { return rail_profile(rail).slope(x); }

double Excitation::wheel_radial_deviation_m(double s) const {
  return wheel_.height_m(s) + (drop_ ? drop_->deviation_m(s) : flat_ ? flat_->radial_deviation_m(s) : 0.0);
}

double Excitation::wheel_radial_slope(double s) const {
  return wheel_.slope(s) + (drop_ ? drop_->slope(s) : flat_ ? flat_->slope(s) : 0.0);
}

std::string Excitation::summary() const {
  std::ostringstream s;
  s << "outer rail: " << outer_.summary() << "; inner rail: " << inner_.summary() << "; wheel: "
    << wheel_.summary() << (flat_ ? "; " + flat_->summary() : std::string())
    << (drop_ ? ", rolling drop " + std::to_string(drop_->depth_m() * 1e3) + " mm deep" : std::string());
  return s.str();
}

Excitation build_excitation(const ExcitationOptions& o, double wheel_radius_m) {
  Excitation e;
  switch (o.kind) {
    case ExcitationKind::none: break;
    case ExcitationKind::corrugation:
      e.outer_.add(o.amplitude_m, o.wavelength_m, o.outer_phase_rad);
      e.inner_.add(o.amplitude_m, o.wavelength_m, o.inner_phase_rad);
      break;
    case ExcitationKind::random: {
      const BandSpectrum spectrum =
          o.spectrum_file.empty()
              ? spectrum_of_profile(o.profile_file, o.shortest_wavelength_m, o.longest_wavelength_m)
              : read_band_spectrum(o.spectrum_file);
      e.outer_ = random_roughness(spectrum, o.random, 0);
      e.inner_ = random_roughness(spectrum, o.random, 1);
      break;
    }
    case ExcitationKind::wheel_flat:
      e.flat_.emplace(o.flat_length_m, wheel_radius_m, o.flat_angle_rad, o.flat_depth_m);
      if (o.flat_form == FlatForm::rolling_drop) e.drop_.emplace(*e.flat_);
      break;
  }
  if (!o.wheel_spectrum_file.empty()) {
    RandomRoughnessOptions wheel = o.random;
    wheel.circumference_m = 2.0 * M_PI * wheel_radius_m;
    e.wheel_ = random_roughness(read_band_spectrum(o.wheel_spectrum_file), wheel, 2);
  }
  return e;
}

}  // namespace railvv::excitation
