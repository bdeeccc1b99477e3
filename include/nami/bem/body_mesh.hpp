// Panel meshes of the bodies the hydrostatics describe (nami::hydro::Body: boxes and vertical cylinders
// at a draft) and of the verification shapes (sphere, floating hemisphere, truncated vertical cylinder),
// with one resolution control, the target panel size. Wetted part only: faces above the waterline are
// cut at z = 0 and dropped above it; faces where two primitives touch (a column standing on a pontoon)
// are not wetted, so a column's footprint is cut out of the pontoon's top (a ring of panels between the
// circle and a rectangle around it) and no panel lies inside the body. See docs/theory/panel_method.md.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "nami/bem/mesh.hpp"
#include "nami/hydro/hydrostatics.hpp"

namespace nami::bem {

struct MeshOptions {
  double panel_size = 0.0;      ///< target largest panel edge [m], > 0 (the mean edge when graded)
  int min_circle_panels = 16;   ///< fewest panels around a circle [-], >= 8 (rounded up to a multiple of 4)
  /// Panel grading toward the sharp edges [-] in [0, 1] (graded_nodes): 0 equal panels, 1 cosine spacing. The
  /// same number of panels on every edge; applies to the boxes' faces (toward their edges) and the cylinders'
  /// sides (toward the bottom edge and the waterline) and disks (radially toward the rim). Default 1 by
  /// measurement: the truncated cylinder's surge, pitch-damping and coupling errors halve or better at equal
  /// panel count, heave moves by 0.3 % (docs/verification.md "Issue 10: panel grading toward sharp edges").
  double edge_grading = 1.0;
};

/// Which ends of an interval graded_nodes clusters its nodes toward.
enum class GradedEnds { both, start, end };

/// Nodes x_0 = a < x_1 < ... < x_count = b (exactly) clustered toward the ends by `grading` g in [0, 1]:
/// x_i = a + (b - a) [(1 - g) s + g c(s)], s = i / count, with c(s) = (1 - cos(pi s)) / 2 toward both ends
/// (cosine spacing), sin(pi s / 2) toward b only, 1 - cos(pi s / 2) toward a only. g = 0 gives equal steps,
/// g = 1 steps shrinking like (pi / count)^2 at a clustered end, against the edge singularity that limits the
/// constant-panel method (the fluid spans 3 pi / 2 around a right-angled edge: phi ~ r^{2/3}, |u| ~ r^{-1/3}). Both ends:
/// the nodes are mirrored about the midpoint (x_i - a = b - x_{count - i} to round-off; bit for bit when a = -b, so
/// that meshes keep their symmetry planes). InvalidArgument for count < 1, a non-finite interval or g outside [0, 1].
std::vector<double> graded_nodes(double a, double b, int count, double grading, GradedEnds ends = GradedEnds::both);

/// The wetted surface of `body` floating at `draft` [m above the baseline], in the mesh frame
/// (z_mesh = z_body - draft; x, y unchanged). Throws InvalidArgument when the body is invalid, the draft
/// is not above the lowest point, or a cylinder standing on a box is not inside the box's top face.
Mesh mesh_body(const hydro::Body& body, double draft, const MeshOptions& options);

/// The lid: panels of size about `panel_size` [m] on the plane z = `z` [m] (<= 0) covering the inside of
/// the mesh's waterline (cells of a grid whose centre lies inside the waterline loops, as capytaine's
/// generate_lid does). Empty when the mesh does not pierce the free surface.
std::vector<Panel> lid_panels(const Mesh& mesh, double panel_size, double z);

/// A sphere of `radius` [m] centred at `centre` (wholly below z = 0 for the solver), with `n_theta`
/// panels from pole to pole and `n_phi` around (>= 3 and >= 4; triangles at the poles).
Mesh mesh_sphere(double radius, const Eigen::Vector3d& centre, int n_theta, int n_phi);

/// The wetted half of a sphere of `radius` [m] floating with its centre on z = 0: `n_theta` panels from
/// the bottom pole to the waterline, `n_phi` around.
Mesh mesh_hemisphere(double radius, int n_theta, int n_phi);

/// A truncated vertical circular cylinder of `radius` and `draft` [m] floating upright (axis on x = y = 0):
/// `n_r` rings on the bottom, `n_z` panels down the side, `n_phi` around; `edge_grading` [-] in [0, 1] clusters
/// the side's panels toward the bottom edge and the waterline and the rings toward the rim (graded_nodes; equal
/// panels by default here, where the counts are given, as in the tests that fix them).
Mesh mesh_vertical_cylinder(double radius, double draft, int n_r, int n_z, int n_phi, double edge_grading = 0.0);

/// "a,b,c" as finite numbers in any order (shape specifications, CLI triples); throws InvalidArgument
/// "<name> [<unit>] must be comma-separated finite numbers, got <text>".
std::vector<double> parse_numbers(std::string_view text, std::string_view name, std::string_view unit);

/// A verification shape from its text form, with panels of about `panel_size` [m] (> 0):
/// "hemisphere:R", "sphere:R,z_centre", "cylinder:R,draft" or "box:L,B,draft" [m] (the CLI's --body);
/// `edge_grading` [-] in [0, 1] grades the box's and the cylinder's panels toward their sharp edges
/// (MeshOptions::edge_grading, the same default; the sphere and hemisphere have none and ignore it).
Mesh mesh_shape(std::string_view spec, double panel_size, double edge_grading = 1.0);

}  // namespace nami::bem
