// The stress suite's mutants: the deliberately broken renderers (PtMutant)
// and inputs a case exists to catch. Built only here.
#pragma once

#include "stress/StressCase.hpp"

namespace ptvk::stress {

// Renderer defects.
StressMutant psi_transposed();   // the psi table's axes swapped (PTINT's flaw)
StressMutant psi_no_tail();      // psi clamped at optical depth 511
StressMutant psi_series_flipped();  // Psi's series in the slope, the slope's sign flipped
StressMutant plain_float_exp();  // 1 - exp(-x), 1 - psi, psi - zeta in plain float
StressMutant raw_scalars();      // scalars uploaded raw, normalised in the shader in float
StressMutant near_path_off();    // class-5 tets dropped
StressMutant far_cut_off();      // segments not cut at the far plane
StressMutant one_bucket_sort();  // no visibility order
StressMutant reversed_sort();    // composited front to back
StressMutant no_zero_tolerance_rounding();  // the zero test's S^2 term alone
StressMutant thickness_from_positions();    // the thick segment from absolute end points
// The mesh moved by `offset` and drawn without recentring in double: the
// float positions then carry eps * offset, which the case's bound excludes.
StressMutant unrecentred_offset(double offset);
// The zero test without any tolerance (and without its rounding term).
StressMutant no_zero_tolerance();
// Precision settings.
StressMutant rgba16f();                           // half-float accumulation
StressMutant coarse_psi_table(std::uint32_t n);   // an n^2 psi table
StressMutant coarse_tf(std::uint32_t texels);     // the TF texture with few texels
// The RGBA16F drift predictor blind to depth complexity (N taken as 1):
// the 10^4-layer case's warning check must then fail.
StressMutant blind_drift_predictor();

}  // namespace ptvk::stress
