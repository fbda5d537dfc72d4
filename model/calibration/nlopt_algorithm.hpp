// The NLopt algorithms the project's searches run, each named once by NLopt's own name ("none": no
// such stage): the track calibration's global and local stages ([calibration.global] and
// [calibration.local] algorithm, model/calibration/track_calibration.hpp) and the consistent
// reading's local stage (`railvv consistent-reading --local-algorithm`,
// uncertainty/consistent_reading.hpp). Every local algorithm here is derivative-free and takes
// bounds, so either search may run any of them.
//
//   o.local = t.choice("algorithm", o.local, calibration::kLocalAlgorithmNames);   // a deck key
//   nlopt::opt opt(calibration::nlopt_algorithm(o.local), n);                      // not for none
//   std::cout << calibration::nlopt_name(o.local);                                 // "LN_BOBYQA"
#pragma once

#include <nlopt.hpp>

#include "model/parsing/name_table.hpp"

namespace railvv::calibration {

enum class GlobalAlgorithm { direct_l, crs2_lm, none };
inline constexpr parsing::NameTable<GlobalAlgorithm, 3> kGlobalAlgorithmNames{
    {{GlobalAlgorithm::direct_l, "GN_DIRECT_L"}, {GlobalAlgorithm::crs2_lm, "GN_CRS2_LM"}, {GlobalAlgorithm::none, "none"}}};

enum class LocalAlgorithm { bobyqa, sbplx, cobyla, none };
inline constexpr parsing::NameTable<LocalAlgorithm, 4> kLocalAlgorithmNames{{{LocalAlgorithm::bobyqa, "LN_BOBYQA"},
                                                                             {LocalAlgorithm::sbplx, "LN_SBPLX"},
                                                                             {LocalAlgorithm::cobyla, "LN_COBYLA"},
                                                                             {LocalAlgorithm::none, "none"}}};

constexpr const char* nlopt_name(GlobalAlgorithm a) { return parsing::name_of(kGlobalAlgorithmNames, a); }
constexpr const char* nlopt_name(LocalAlgorithm a) { return parsing::name_of(kLocalAlgorithmNames, a); }

// NLopt's enum for a stage that runs; none: std::invalid_argument (the caller skips the stage).
nlopt::algorithm nlopt_algorithm(GlobalAlgorithm a);
nlopt::algorithm nlopt_algorithm(LocalAlgorithm a);

}  // namespace railvv::calibration
