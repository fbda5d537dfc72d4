#include "model/calibration/nlopt_algorithm.hpp"

#include <stdexcept>
#include <string>

namespace railvv::calibration {
namespace {

[[noreturn]] void no_stage(const char* name) {
  throw std::invalid_argument(std::string("nlopt_algorithm: '") + name + "' runs no stage");
}

}  // namespace

nlopt::algorithm nlopt_algorithm(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::direct_l: return nlopt::GN_DIRECT_L;
    case GlobalAlgorithm::crs2_lm: return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::none: break;
  }
  no_stage(nlopt_name(a));
}

nlopt::algorithm nlopt_algorithm(LocalAlgorithm a) {
  switch (a) {
    case LocalAlgorithm::bobyqa: return nlopt::LN_BOBYQA;
    case LocalAlgorithm::sbplx: return nlopt::LN_SBPLX;
    case LocalAlgorithm::cobyla: return nlopt::LN_COBYLA;
    case LocalAlgorithm::none: break;
  }
  no_stage(nlopt_name(a));
}

}  // namespace railvv::calibration
