// Procedural closed surfaces for the chair's source assets: tubes, boxes, rounded boxes and
// tori (optionally with a tread), all outward wound so MuJoCo sees a positive volume.
#pragma once

#include "wheeltwin/mesh/triangle_mesh.hpp"

namespace make_chair_assets {

using wheeltwin::mesh::TriangleMesh;
using wheeltwin::mesh::Vec3;

/// A closed cylinder of `radius` [m] from a to b with `segments` sides.
TriangleMesh tube(const Vec3& a, const Vec3& b, double radius, int segments = 16);

/// A box with centre c and half sizes h [m].
TriangleMesh box(const Vec3& c, const Vec3& h);

/// A rounded box (superellipsoid with exponent 0.2 for flat faces and soft edges) with
/// centre c and half sizes h [m].
TriangleMesh rounded_box(const Vec3& c, const Vec3& h, int rings = 12, int segments = 24);

/// A torus about the y axis (a wheel's axle) centred at the origin: tube centre radius R_m,
/// elliptical section with radial half axis a_m and axial half axis b_m. With `blocks` > 0
/// the outer face carries that many tread blocks separated by grooves `groove_m` deep.
TriangleMesh wheel_torus(double R_m, double a_m, double b_m, int nu, int nv, int blocks = 0,
                         double groove_m = 0.0);

/// The mesh mirrored in y (winding reversed so it stays outward).
TriangleMesh mirror_y(const TriangleMesh& m);

/// The mesh with every position scaled by s (e.g. 1000 to write millimetres).
TriangleMesh scaled(const TriangleMesh& m, double s);

/// The mesh turned from z-up to y-up: (x, y, z) -> (x, z, -y).
TriangleMesh to_y_up(const TriangleMesh& m);

}  // namespace make_chair_assets
