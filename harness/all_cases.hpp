// Every case of the bench. Each topic file under verification/, validation/ and calibration/
// exposes one `add_<topic>_cases(CaseRegistry&)`; all_cases.cpp calls them in a fixed order.
#pragma once

#include "bench/case_registry.hpp"

namespace railvv::harness {
CaseRegistry all_cases();
}
