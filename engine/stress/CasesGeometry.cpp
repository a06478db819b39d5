// Thickness extremes (slivers, needles, caps, edge-on and degenerate tets)
// and coordinate extremes (offsets, scales, anisotropy).
#include "stress/CaseMeshes.hpp"
#include "stress/CaseScenes.hpp"
#include "stress/ErrorModel.hpp"
#include "stress/Mutants.hpp"
#include "stress/StressCases.hpp"

#include <algorithm>
#include <cmath>

namespace ptvk::stress {

namespace {

const glm::dvec3 kOrange(0.9, 0.5, 0.2);

void add_slivers(std::vector<StressCase>& out) {
    for (double h : {1e-3, 1e-6}) {
        StressCase k;
        k.group = "thickness";
        k.name = "sliver h=" + sci(h);
        k.make_mesh = [h] { return single({glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {1, 1, h}}); };
        const double tau = 0.7 / h;  // alpha ~ 0.5 at the thickest point
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, tau));
        down_z(k.scene);
        k.skip_silhouettes = true;
        // The thickness of a tet of extent E = 1 and height h comes from
        // points each rounded to eps E, so dl <= 2 eps E and rho = 2 eps E /
        // h; at x = tau l <= 0.7 the alpha error is rho x e^-x (saturation),
        // plus 3 eps of the signal (exp, blend). (Forming it from vertex
        // differences would tighten h = 1e-6 further.)
        const double rho = 2.0 * kFloatEps / h;
        k.rel = 3 * kFloatEps;
        k.abs = thickness_alpha_error(rho, 0.7);
        k.why = "thickness from points rounded to eps E: rho = 2 eps E/h, times x e^-x (x <= 0.7)";
        k.mutant = unrecentred_offset(1e3);
        out.push_back(std::move(k));
    }
    {
        // The same sliver 1000 units from the recentring origin along its
        // thin axis (a discarded repeated-vertex tet moves the mesh centre),
        // its heights exact in float (h = 2^-10 is 16 ulps of 1000), its
        // projection a quad whose diagonals cross off their midpoints.
        // The thick segment formed from vertex differences carries
        // eps * E; taken as the difference of its two end points it would
        // carry eps * 1000, 6% of h.
        StressCase k;
        k.group = "thickness";
        k.name = "sliver h=2^-10, 1e3 from the origin";
        const double h = std::ldexp(1.0, -10), z = 1000.0;
        k.make_mesh = [h, z] {
            TetMesh m = single({glm::dvec3(0, 0, z), {1, 0, z}, {0.1, 1, z}, {0.9, 0.8, z + h}});
            m.positions.push_back({0.5, 0.5, -z});
            m.tets.push_back({4, 4, 4, 4});
            m.scalars[0].values.push_back(m.scalars[0].values[0]);
            return m;
        };
        const double tau = 0.7 / h;
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, tau));
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.eye = glm::dvec3(0.55, 0.47, z + 1.2);
        k.scene.camera.target = glm::dvec3(0.5, 0.5, z);
        k.scene.camera.ortho_height = 1.6;
        k.skip_silhouettes = true;
        // As the sliver at the origin: rho = 2 eps E / h with E = 1.
        const double rho = 2.0 * kFloatEps / h;
        k.rel = 3 * kFloatEps;
        k.abs = thickness_alpha_error(rho, 0.7);
        k.why = "thickness from vertex differences: rho = 2 eps E/h (not eps |x|/h), times x e^-x (x <= 0.7)";
        k.mutant = thickness_from_positions();
        out.push_back(std::move(k));
    }
}

void add_needle_and_cap(std::vector<StressCase>& out) {
    {
        StressCase k;
        k.group = "thickness";
        k.name = "needle 1e-3 x 10";
        k.make_mesh = [] { return single({glm::dvec3(0, 0, 0), {1e-3, 0, 0}, {0, 1e-3, 0}, {0.3, 0.2, 10.0}}); };
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, 0.3));
        // Seen end-on (orthographic, along the needle, the base filling the
        // view): every covered pixel's ray runs up to 10 units inside a tet
        // whose cross-section is 1e-3.
        const glm::dvec3 axis = glm::dvec3(0.3, 0.2, 10.0) - glm::dvec3(1e-3 / 3.0, 1e-3 / 3.0, 0.0);
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::normalize(axis);
        k.scene.camera.target = glm::dvec3(1e-3 / 3.0, 1e-3 / 3.0, 0.0);
        k.scene.camera.ortho_height = 1.6e-3;
        k.skip_silhouettes = true;
        // The rasteriser snaps fan vertices to 1/256 pixel, moving the
        // planes l is interpolated from: l changes by 10 over ~25 pixels,
        // so l moves by up to 10 / 25 / 256 and alpha by tau times that
        // (saturation is not reached: tau l <= 3 ... taken as 1).
        k.rel = 3 * kFloatEps;
        k.abs = 0.3 * 10.0 / 25.0 / 256.0 + thickness_alpha_error(2.0 * kFloatEps * 10.0 / 1e-3, 3.0);
        k.why = "subpixel snap: tau * (l_max / 25 px) / 256 + thickness rho = 2 eps E/h";
        k.mutant = unrecentred_offset(1e2);
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "cap h=1e-4";
        k.make_mesh = [] { return single({glm::dvec3(0, 0, 0), {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 1e-4}}); };
        k.scene = base_scene(Colouring::Preintegrated, flat_tf(kOrange, 5e3));
        down_z(k.scene);
        k.skip_silhouettes = true;
        // Class 1 with a thin apex: x = tau h <= 0.5; rho = 2 eps E / h.
        k.rel = 400.0 * kFloatEps;
        k.abs = thickness_alpha_error(2.0 * kFloatEps / 1e-4, 0.5);
        k.why = "thickness rho = 2 eps E/h times x e^-x (x <= 0.5) + 400 eps (1 - psi, psi - zeta)";
        k.mutant = unrecentred_offset(1e3);
        out.push_back(std::move(k));
    }
}

void add_edge_on(std::vector<StressCase>& out) {
    {
        StressCase k;
        k.group = "thickness";
        k.name = "edge-on: all 24 class-3 and 12 class-4 cases";
        // Moved off the integer grid (by 0.3, 0.7), framed by a height that
        // is no power of two and rolled 0.5 rad, so the projected points
        // round (differently for each vertex) and the
        // zero tests see |cross| of a few eps |p| S, not 0: the tolerance
        // is what keeps every case class 3 or 4.
        k.make_mesh = [] { return transformed(edge_on_tets(), 1.0, glm::dvec3(0.3, 0.7, 0.0)); };
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, 0.4), 96);
        k.scene.camera.projection = Projection::Orthographic;
        k.scene.camera.direction = glm::dvec3(0.0, 0.0, 1.0);
        k.scene.camera.ortho_height = 61.3;
        k.scene.camera.up = glm::dvec3(std::sin(0.5), std::cos(0.5), 0.0);  // rolled: rotated NDC rounds
        k.skip_silhouettes = true;
        // Only the float thickness (extent 4, thickness >= 1 at the thick
        // vertex: rho = 16 eps (1 + 4)) saturated, and 3 eps of the signal.
        k.rel = 3 * kFloatEps;
        k.abs = thickness_alpha_error(16.0 * kFloatEps * 5.0, 1.2);
        k.why = "zero tests within the rounding tolerance; float thickness rho = 80 eps times x e^-x; classes exact";
        k.class_counts = {{3, 24}, {4, 12}, {0, 0}};
        k.mutant = no_zero_tolerance();
        out.push_back(std::move(k));
    }
    {
        // An axis-aligned grid seen exactly along its cells'
        // main diagonal (1, 1, 1), which every tet of the six-tet split
        // shares: each projects with two coincident vertices (class 4, an
        // exact degeneracy), but the projection's 1/sqrt 3 terms round, so
        // the float cross products are eps |p| S, not 0. Placed off the
        // screen centre (NDC ~0.8), cells of about one pixel at 4K. Rendered
        // small (the classification depends on NDC only, not the image
        // size); every tet must get the class of its exact degeneracy (the
        // CPU classifier in double).
        StressCase k;
        k.group = "thickness";
        k.name = "edge-on grid off-centre, 4K pixel cells";
        k.make_mesh = [] { return grid({6, 6, 2}, {0.0, 0.0, 0.0}, {6.0, 6.0, 2.0}, GeneratorField::RampZ); };
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, 0.4), 32);
        k.scene.camera.projection = Projection::Orthographic;
        const double height = 3000.0;
        const glm::dvec3 centre(3.0, 3.0, 1.0), dir = glm::normalize(glm::dvec3(1.0));
        const glm::dvec3 right = glm::normalize(glm::cross(-dir, glm::dvec3(0.0, 0.0, 1.0)));
        const glm::dvec3 up = glm::cross(right, -dir);
        const glm::dvec3 target = centre - 0.4 * height * (right + up);
        k.scene.camera.ortho_height = height;
        k.scene.camera.up = glm::dvec3(0.0, 0.0, 1.0);
        k.scene.camera.target = target;
        k.scene.camera.eye = target + 10.0 * dir;
        k.scene.camera.near_plane = 1.0;
        k.scene.camera.far_plane = 100.0;
        k.class_counts_from_exact_classifier = true;
        k.exact = false;
        k.rel = 3 * kFloatEps;
        k.abs = thickness_alpha_error(16.0 * kFloatEps * 5.0, 1.0);
        k.why = "classes = the exact degeneracies (tolerance scaled by eps |p| S); image as the float thickness";
        k.mutant = no_zero_tolerance_rounding();
        out.push_back(std::move(k));
    }
}

void add_degenerate(std::vector<StressCase>& out) {
    {
        StressCase k;
        k.group = "thickness";
        k.name = "collinear vertices (discarded)";
        k.make_mesh = [] { return single({glm::dvec3(0, 0, 0), {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}); };
        k.scene = base_scene(Colouring::Preintegrated, flat_tf(kOrange, 50.0));
        k.scene.camera.direction = glm::dvec3(0.3, -0.5, 1.0);
        k.exact = true;
        k.why = "exact: no volume, nothing may be drawn (no mutant: there is no error to miss)";
        k.class_counts = {{0, 1}};
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "repeated vertices (Spx-like) in a slab";
        k.make_mesh = [] {
            TetMesh m = slab(0.5, GeneratorField::Constant);
            const std::size_t n = m.tets.size();
            for (std::size_t i = 0; i < n; i += 3) {
                const Tet t = m.tets[i];
                m.tets.push_back({t[0], t[1], t[2], t[0]});
                m.tets.push_back({t[1], t[1], t[3], t[2]});
            }
            return m;
        };
        k.scene = base_scene(Colouring::Preintegrated, flat_tf(kOrange, 3.0));
        down_z(k.scene);
        k.skip_silhouettes = true;
        // As the plain slab of tau d = 1.5 (the degenerate tets add nothing).
        k.rel = 18 * kFloatEps + 400.0 * kFloatEps;
        k.abs = thickness_alpha_error(fan_thickness_rho(4.0, 0.08), 1.65);
        k.why = "degenerate tets add nothing: as the plain slab (C alpha exact, float only)";
        k.mutant = rgba16f();
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "thickness";
        k.name = "only repeated-vertex tets (discarded)";
        k.make_mesh = [] {
            TetMesh m = single({glm::dvec3(0, 0, 0), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
            m.tets = {{0, 1, 2, 0}, {1, 1, 1, 3}, {2, 3, 3, 2}};
            return m;
        };
        k.scene = base_scene(Colouring::Average, flat_tf(kOrange, 10.0));
        k.exact = true;
        k.why = "exact: no volume, nothing may be drawn (no mutant: there is no error to miss)";
        k.class_counts = {{0, 3}};
        out.push_back(std::move(k));
    }
}

// The slab again, moved and scaled; tau scales inversely so the optical
// depth is the same. Recentring in double before the float upload is what
// makes the offset case work.
void add_coordinates(std::vector<StressCase>& out) {
    struct Placement {
        const char* name;
        double scale;
        glm::dvec3 offset;
        glm::dvec3 axes;
    };
    const Placement placements[] = {
        {"offset 1e6, extent 1e-2", 5e-3, glm::dvec3(1e6, -1e6, 1e6), glm::dvec3(1.0)},
        {"scale 1e-6", 1e-6, glm::dvec3(0.0), glm::dvec3(1.0)},
        {"scale 1e6", 1e6, glm::dvec3(0.0), glm::dvec3(1.0)},
        {"anisotropic 1000:1:0.05", 1.0, glm::dvec3(0.0), glm::dvec3(1000.0, 1.0, 0.1)},
    };
    for (const Placement& pl : placements) {
        StressCase k;
        k.group = "coordinates";
        k.name = pl.name;
        k.make_mesh = [pl] { return transformed(slab(0.5, GeneratorField::RampZ, 3), pl.scale, pl.offset, pl.axes); };
        const double thick = 0.5 * pl.scale * pl.axes.z;
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.5 / thick, 3.0 / thick));
        down_z(k.scene);
        // Frame the y extent (2 units before scaling) for the anisotropic
        // slab, which the bounds' diagonal would shrink to nothing on screen.
        if (pl.axes.x != pl.axes.y) k.scene.camera.ortho_height = 2.5 * pl.scale * pl.axes.y;
        k.skip_silhouettes = true;
        // As the unit slab with tau d from 0.5 to 3 (recentred in double,
        // every length scales): psi lookup dC psi_err(q <= 1) + the
        // thickness rho (x e^-x + dC) with rho = 16 eps (1 + E / h), E the
        // slab's largest extent and h its thickness (the anisotropic slab:
        // E / h = 1e4).
        const double ratio = std::max(pl.axes.x, pl.axes.y) / pl.axes.z;
        const double rho = 16.0 * kFloatEps * (1.0 + ratio);
        k.rel = 27 * kFloatEps + 400.0 * kFloatEps;
        k.abs = 0.9 * psi_abs_error(1.0) + rho * (saturation(3.0) + 0.9);
        k.why = "recentred in double: as the unit slab (psi dC psi_err + thickness rho (1/e + dC))";
        k.mutant = unrecentred_offset(1e3 * pl.scale * std::max(pl.axes.x, pl.axes.y));
        if (pl.offset != glm::dvec3(0.0)) k.mutant = unrecentred_offset(0.0);
        out.push_back(std::move(k));
    }
}

}  // namespace

void add_geometry_cases(std::vector<StressCase>& out) {
    add_slivers(out);
    add_needle_and_cap(out);
    add_edge_on(out);
    add_degenerate(out);
    add_coordinates(out);
}

}  // namespace ptvk::stress
