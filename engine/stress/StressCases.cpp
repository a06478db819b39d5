#include "stress/StressCases.hpp"

#include "stress/StressRunner.hpp"

namespace ptvk::stress {

std::vector<StressCase> stress_cases() {
    std::vector<StressCase> out;
    add_extinction_cases(out);
    add_geometry_cases(out);
    add_camera_cases(out);
    add_field_cases(out);
    return out;
}

}  // namespace ptvk::stress
