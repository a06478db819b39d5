// PtMutant: the stress suite's deliberate defects, one flag each.
#pragma once

namespace ptvk {

// Deliberate defects for the stress suite's mutants only (engine/stress):
// each stress case renders once more with the defect its bound exists to
// catch, and that render must fail the bound. Never read from a scene file
// or set by any command but `ptvk stress`; the default is no defect.
struct PtMutant {
    bool psi_transposed = false;      // psi table uploaded transposed (the public PTINT code's flaw)
    bool psi_no_tail = false;         // psi clamped at the table's edge (no rescaled tail)
    bool psi_series_flipped = false;  // Psi's series in the slope with the slope's sign flipped
    bool plain_float_exp = false;     // 1 - exp(-x), 1 - psi, psi - zeta in plain float
    bool raw_scalars = false;         // scalars uploaded as raw floats, normalised in the shader
    bool near_path_off = false;       // class-5 (near-plane) tets dropped, as VTK does
    bool far_cut_off = false;         // segments not cut at the far plane
    bool one_bucket_sort = false;     // no visibility order: tets drawn in index order
    bool reversed_sort = false;       // the order reversed: composited front to back
    bool zero_tolerance_s2 = false;   // classification zero test without its rounding term
    bool no_recentre = false;         // positions uploaded as float without recentring in double
    bool thickness_from_positions = false;  // the thick segment as X1 - X0 of absolute positions (not differences)
};

}  // namespace ptvk
