#pragma once

#include <string>
#include <vector>

#include "shapes/synthetic_object.h"

namespace gbc {

// Named synthetic objects with realistic dimensions (metres), each an implicit union of
// superquadrics meshed watertight with per-part ground truth (see synthetic_object.h), except
// sphere_762 which is the thesis' UV sphere. Objects stand on z = 0 or lie along +z; each
// description gives the parts and sizes.
//
//   three_spheres_2500, three_spheres_5000, three_spheres_19000
//        three spheres of radius 50 mm, centres on an equilateral triangle of side 70 mm in
//        z = 0 (centred on the origin), so that all three pairwise creases meet in two concave
//        corners on the z axis (thesis figs. 3.14, 5.2: 2524, 5091, 19020 points); the name
//        gives the default vertex count.
//   sphere_762   UV sphere of radius 50 mm, 20 stacks x 40 slices: exactly 762 vertices (thesis
//        5.2.1). Resolution options do not apply to it; noise does.
//   mug          body: cylinder r 40 mm, h 100 mm; handle: bent cylinder 12 x 18 mm section,
//        bent through 180 degrees on a 32 mm radius, ends sunk 6 mm into the body.
//   bottle       body: rounded cylinder r 36 mm, h 200 mm; neck: cylinder r 13 mm, h 90 mm,
//        tapered (kx = ky = -0.3) so it narrows upwards, 10 mm inside the body.
//   hammer       handle: rounded bar 30 x 22 x 300 mm along z; head: cylinder r 16 mm,
//        length 110 mm along x at the top.
//   screwdriver  handle: rounded cylinder r 16 mm, h 100 mm; shaft: cylinder r 4 mm, h 120 mm.
//   spoon        bowl: flat ellipsoid 70 x 44 x 16 mm; handle: flat rounded bar
//        150 x 18 x 8 mm along x.
//   pan          pan: flat cylinder r 120 mm, h 50 mm; handle: rounded bar 180 x 28 x 20 mm
//        along x, 15 mm inside the rim.
//   wine_glass   bowl: tapered ellipsoid 110 mm tall, 83 mm at its widest (a1 = a2 = 40 mm,
//        kx = ky = -0.2: narrowing upwards, widest below its middle); stem:
//        cylinder r 5 mm, h 80 mm; foot: flat rounded disc r 35 mm, h 10 mm.
//
// Default resolution: 6,000 vertices, except the three-sphere family (its name). Parts thinner
// than three grid cells force a finer grid, so objects with thin parts come out denser (see
// SuperquadricUnionMeshOptions::min_cells_across).

/// Names accepted by make_named_object, in a stable order.
std::vector<std::string> list_named_objects();

/// One line describing the named object (parts and dimensions).
/// @throws std::invalid_argument on an unknown name (message lists the known names).
std::string describe_named_object(const std::string& name);

/// Generates a named object.
/// @param name    one of list_named_objects().
/// @param options resolution (0 target: the object's default) and noise.
/// @throws std::invalid_argument on an unknown name, listing the known ones, or on invalid options.
SyntheticObject make_named_object(const std::string& name, const SyntheticObjectOptions& options = {});

/// The named object meshed at about `factor` times its default vertex count (within 10 % when
/// the mesher allows). target_vertices alone does not coarsen objects with thin parts (the mesher
/// keeps min_cells_across cells across the thinnest part), so the grid cell is set: the default
/// mesh's mean edge length / sqrt(factor), corrected twice at most from the count it gave
/// (count ~ 1 / cell^2). Noise options apply as in make_named_object.
/// @param factor > 0, e.g. 0.5 for half and 2 for double resolution.
/// @throws std::invalid_argument for sphere_762 (a fixed mesh), an unknown name, factor <= 0 or
///         not finite, or invalid options.
SyntheticObject make_named_object_at_resolution(const std::string& name, double factor,
                                                const SyntheticObjectOptions& options = {});

}  // namespace gbc
