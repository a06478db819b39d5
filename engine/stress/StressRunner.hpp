// Runs stress cases: each case once as written and once as its mutant,
// against the exact reference, with the checks of StressCase.
#pragma once

#include "core/Result.hpp"
#include "stress/StressCase.hpp"
#include "vk/Device.hpp"

#include <vector>

namespace ptvk::stress {

// Every case, group by group (StressCases.hpp).
std::vector<StressCase> stress_cases();

Result<StressResult> run_stress_case(vk::Device& device, const StressCase& c);

}  // namespace ptvk::stress
