// The stress cases, one function per group (each in its own file).
#pragma once

#include "stress/StressCase.hpp"

#include <vector>

namespace ptvk::stress {

void add_extinction_cases(std::vector<StressCase>& out);  // CasesExtinction.cpp
void add_geometry_cases(std::vector<StressCase>& out);    // CasesGeometry.cpp: thickness, coordinates
void add_camera_cases(std::vector<StressCase>& out);      // CasesCamera.cpp
void add_field_cases(std::vector<StressCase>& out);       // CasesField.cpp: scalar/TF, accumulation, ordering

}  // namespace ptvk::stress
