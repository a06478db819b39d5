// Cameras: outside, inside the mesh, tiny near planes, a near plane that
// cuts the mesh, and wide-angle perspective close up.
#include "stress/CaseMeshes.hpp"
#include "stress/CaseScenes.hpp"
#include "stress/ErrorModel.hpp"
#include "stress/Mutants.hpp"
#include "stress/StressCases.hpp"

#include <cmath>

namespace ptvk::stress {

namespace {

// The blob field, linear TF tau 0.2..4 (per tet q <= 4 * 0.35 / 2 = 0.7),
// ~20 segments per ray: psi lookup dC psi_err(0.7) + thickness (rho 16 eps
// (1 + D/h), D ~ 5, h ~ 0.05 where it matters) + 3 eps per segment.
void blob_bound(StressCase& k) {
    const double rho = fan_thickness_rho(5.0, 0.05);
    k.rel = 60 * kFloatEps + 400.0 * kFloatEps;
    k.abs = 0.9 * psi_abs_error(0.7) + rho * (saturation(4.0) + 0.9);
}

// Perspective views of the blobs: centroid distance is not a visibility
// order for neighbouring cells seen obliquely, and a misordered pair moves
// colour (never alpha) by a_i a_j |C_i - C_j|. These cases check the
// camera paths, not the sort (the ordering group does), so their colour is
// constant and tau alone follows the scalar (0.2..4): compositing is then
// order independent. Perspective adds the vertex snap, tau_max l_cell /
// cell_px / 256 with cells of 0.43 over ~3 px (outside) or more (inside).
TransferFunction grey_ramp() {
    TransferFunction tf = linear_tf(0.2, 4.0);
    for (auto& p : tf.points) p.color = {0.9, 0.5, 0.2};
    return tf;
}

void perspective_blob_bound(StressCase& k) {
    blob_bound(k);
    k.abs += snap_alpha_error(4.0, 0.43, 3.0);
}

}  // namespace

void add_camera_cases(std::vector<StressCase>& out) {
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        StressCase k;
        k.group = "camera";
        k.name = p == Projection::Perspective ? "outside, perspective" : "outside, orthographic";
        k.make_mesh = blobs;
        k.scene.camera.projection = p;
        k.skip_silhouettes = true;
        if (p == Projection::Orthographic) {
            // View-depth order of a convex grid seen orthographically: the
            // colour ramp is composited in order.
            k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.2, 4.0));
            k.scene.camera.projection = p;
            blob_bound(k);
            k.why = "linear TF, in order: psi dC psi_err(0.7) + thickness rho (1/e + dC)";
            k.mutant = one_bucket_sort();
        } else {
            k.scene = base_scene(Colouring::Preintegrated, grey_ramp());
            perspective_blob_bound(k);
            k.why = "constant colour, tau ramp: psi + thickness rho (1/e + dC) + vertex snap tau l_cell/cell_px/256";
            k.mutant = unrecentred_offset(1e4);
        }
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "inside the mesh (auto near plane)";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Preintegrated, grey_ramp());
        k.scene.camera.eye = glm::dvec3(0.1, 0.05, 0.2);
        k.scene.camera.target = glm::dvec3(1.0, 0.3, -0.5);
        k.scene.camera.fov_y_deg = 60.0;
        // The reference starts on the near plane as PT does (the gap from
        // the eye is the camera's, not PT's error).
        k.reference_from_near_plane = true;
        k.skip_silhouettes = true;
        perspective_blob_bound(k);
        k.why = "constant colour, tau ramp: near-plane path (exact ray-tet in float) + as outside, perspective";
        k.mutant = near_path_off();
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "inside, near plane 1e-7";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Average, flat_tf({0.9, 0.5, 0.2}, 2.0));
        k.scene.camera.eye = glm::dvec3(-0.3, 0.1, 0.0);
        k.scene.camera.target = glm::dvec3(1.0, 0.0, 0.2);
        k.scene.camera.near_plane = 1e-7;
        k.scene.camera.fov_y_deg = 70.0;
        // Constant TF: exact in real arithmetic. The near-plane path
        // intersects in float: entry/exit t good to ~16 eps of the ray's
        // length (~2), so alpha to tau 32 eps e^-x <= 2 * 32 eps / e... per
        // tet, ~20 tets: 40 * 32 eps * 2.
        k.rel = 60 * kFloatEps;
        k.abs = 40.0 * 32.0 * kFloatEps * 2.0;
        k.why = "constant TF: exact; the near-plane path's float entry/exit, 32 eps of the ray per tet, 20 tets";
        k.mutant = near_path_off();
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "near plane cutting the mesh";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Preintegrated, grey_ramp());
        k.scene.camera.eye = glm::dvec3(0.4, 0.3, 2.2);
        k.scene.camera.target = glm::dvec3(0.0);
        k.scene.camera.near_plane = 1.6;  // 0.6 into the mesh
        k.reference_from_near_plane = true;
        k.skip_silhouettes = true;
        perspective_blob_bound(k);
        k.why = "constant colour, tau ramp; reference clipped at the near plane too: as outside, perspective";
        k.mutant = near_path_off();
        out.push_back(std::move(k));
    }
    {
        // A user far plane that cuts the mesh; PT cuts each
        // segment there and the reference stops its rays there.
        StressCase k;
        k.group = "camera";
        k.name = "far plane cutting the mesh";
        k.make_mesh = blobs;
        k.scene = base_scene(Colouring::Preintegrated, grey_ramp());
        k.scene.camera.eye = glm::dvec3(0.4, 0.3, 2.8);
        k.scene.camera.target = glm::dvec3(0.0);
        k.scene.camera.near_plane = 0.5;
        k.scene.camera.far_plane = 2.9;  // about the middle of the mesh
        k.skip_silhouettes = true;
        // The cut plane is one more boundary: as outside, perspective; the
        // far plane's own pixels (where it meets a tet face) are interior
        // and not masked, so the cut's float depth (eps * far) is covered
        // by the thickness term.
        perspective_blob_bound(k);
        k.why = "constant colour, tau ramp; both clipped at the far plane: as outside, perspective";
        k.mutant = far_cut_off();
        out.push_back(std::move(k));
    }
    // A close wide-angle camera (fov 90) on one large tet
    // and on a slab, away from silhouettes, bound 1e-3.
    {
        StressCase k;
        k.group = "camera";
        k.name = "fov 90 close up, one large tet";
        k.make_mesh = [] {
            TetMesh m = single({glm::dvec3(-10, -10, 0), {10, -10, 0}, {0, 10, 0}, {0, 0, -8}});
            m.scalars[m.active_scalar].values = {0.0, 0.3, 0.6, 1.0};
            return m;
        };
        k.scene = base_scene(Colouring::Preintegrated, linear_tf(0.02, 0.3), 48);
        k.scene.camera.eye = glm::dvec3(0.5, 0.3, 1.5);
        k.scene.camera.target = glm::dvec3(0.0, 0.0, -3.0);
        k.scene.camera.fov_y_deg = 90.0;
        k.skip_silhouettes = true;
        k.rel = 0.0;
        k.abs = 1e-3;
        k.why = "the issue's bound: 1e-3 away from silhouettes (float and psi are far below it)";
        k.mutant = psi_transposed();
        out.push_back(std::move(k));
    }
    {
        StressCase k;
        k.group = "camera";
        k.name = "fov 90 close up, slab";
        k.make_mesh = [] { return slab(0.5, GeneratorField::RampZ, 3); };
        // Constant colour, tau linear in s (0.5..8): compositing is then
        // order independent, so the error is the perspective path's alone
        // (centroid order is not a visibility order this close: with a
        // colour ramp the same view is off by ~0.06, a sorting error).
        TransferFunction tf = linear_tf(0.5, 8.0);
        for (auto& p : tf.points) p.color = {0.9, 0.5, 0.2};
        k.scene = base_scene(Colouring::Preintegrated, tf, 48);
        k.scene.camera.eye = glm::dvec3(0.1, 0.05, 0.9);
        k.scene.camera.target = glm::dvec3(0.0, 0.0, 0.0);
        k.scene.camera.fov_y_deg = 90.0;
        k.skip_silhouettes = true;
        k.rel = 0.0;
        k.abs = 1e-3;
        k.mutant = unrecentred_offset(1e5);
        k.why = "the issue's bound: 1e-3 away from silhouettes";
        
        out.push_back(std::move(k));
    }
}

}  // namespace ptvk::stress
