// Reads the [excitation] table of a deck into excitation::ExcitationOptions.
//
//   [excitation]
//   kind = "random"            # "none" (default), "corrugation", "random", "wheel_flat"
//   spectrum = "ISO3095"       # built-in ISO 3095 limit, or a band-spectrum CSV path
//   seed = 7
//
// Keys (docs/deck-reference.md#excitation): kind, wavelength_m, amplitude_m, outer_phase_rad, inner_phase_rad,
// spectrum, profile, shortest_wavelength_m, longest_wavelength_m, seed, components_per_band,
// wheel_spectrum, flat_length_m, flat_angle_rad, flat_depth_m, flat_form.
#pragma once

#include "model/deck/deck.hpp"
#include "model/excitation/excitation.hpp"

namespace railvv::deck {

// Reads root's [excitation] (absent: no excitation) and finishes it.
excitation::ExcitationOptions read_excitation(DeckTable root);

}  // namespace railvv::deck
