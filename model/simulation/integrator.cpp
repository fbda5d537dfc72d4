#include "model/simulation/integrator.hpp"

#include <sstream>

namespace railvv::simulation {

std::string StepTiming::summary(long steps) const {
  std::ostringstream s;
  const double per = steps > 0 ? 1e6 / steps : 0.0;
  s << "per step: contact " << contact_s * per << " us, wheelset " << wheelset_s * per << " us, track " << track_s * per
    << " us (the rails' passes " << rails_s * per << " us)";
  return s.str();
}

}  // namespace railvv::simulation
