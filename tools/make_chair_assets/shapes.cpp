#include "shapes.hpp"

#include <cmath>

namespace make_chair_assets {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 add(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 mul(const Vec3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return mul(a, 1.0 / n);
}
std::uint32_t u32(std::size_t i) {
  return static_cast<std::uint32_t>(i);
}

// signed power used by the superellipsoid
double spow(double v, double e) {
  return std::copysign(std::pow(std::abs(v), e), v);
}

// a closed grid surface: rows of `cols` vertices wrapped in u, poles at both ends
TriangleMesh capped_grid(const std::vector<Vec3>& rows, int nrows, int cols, const Vec3& top,
                         const Vec3& bottom) {
  TriangleMesh m;
  m.positions.push_back(top);
  m.positions.insert(m.positions.end(), rows.begin(), rows.end());
  m.positions.push_back(bottom);
  const auto at = [&](int r, int c) { return u32(1 + r * cols + (c % cols)); };
  const auto last = u32(m.positions.size() - 1);
  for (int c = 0; c < cols; ++c) {
    m.faces.push_back({0, at(0, c), at(0, c + 1)});
    for (int r = 0; r + 1 < nrows; ++r) {
      m.faces.push_back({at(r, c), at(r + 1, c), at(r + 1, c + 1)});
      m.faces.push_back({at(r, c), at(r + 1, c + 1), at(r, c + 1)});
    }
    m.faces.push_back({at(nrows - 1, c), last, at(nrows - 1, c + 1)});
  }
  return m;
}

}  // namespace

TriangleMesh tube(const Vec3& a, const Vec3& b, double radius, int segments) {
  // frame around the axis a -> b
  const Vec3 axis = unit({b[0] - a[0], b[1] - a[1], b[2] - a[2]});
  const Vec3 helper = std::abs(axis[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  const Vec3 e1 = unit(cross(helper, axis));
  const Vec3 e2 = cross(axis, e1);
  std::vector<Vec3> rows;
  for (const Vec3& centre : {a, b}) {
    for (int c = 0; c < segments; ++c) {
      const double t = 2 * kPi * c / segments;
      rows.push_back(
          add(centre, add(mul(e1, radius * std::cos(t)), mul(e2, radius * std::sin(t)))));
    }
  }
  // poles: the end centres, a first (outward winding: b end counter-clockwise about axis)
  TriangleMesh m = capped_grid(rows, 2, segments, a, b);
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

TriangleMesh box(const Vec3& c, const Vec3& h) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({c[0] + (i & 1 ? h[0] : -h[0]), c[1] + (i & 2 ? h[1] : -h[1]),
                           c[2] + (i & 4 ? h[2] : -h[2])});
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh rounded_box(const Vec3& c, const Vec3& h, int rings, int segments) {
  constexpr double e = 0.2;  // exponent: 1 is an ellipsoid, towards 0 a box
  std::vector<Vec3> rows;
  for (int r = 1; r < rings; ++r) {
    const double th = kPi * r / rings;  // from +z down to -z
    for (int s = 0; s < segments; ++s) {
      const double ph = 2 * kPi * s / segments;
      rows.push_back({c[0] + h[0] * spow(std::sin(th), e) * spow(std::cos(ph), e),
                      c[1] + h[1] * spow(std::sin(th), e) * spow(std::sin(ph), e),
                      c[2] + h[2] * spow(std::cos(th), e)});
    }
  }
  return capped_grid(rows, rings - 1, segments, {c[0], c[1], c[2] + h[2]},
                     {c[0], c[1], c[2] - h[2]});
}

TriangleMesh wheel_torus(double R_m, double a_m, double b_m, int nu, int nv, int blocks,
                         double groove_m) {
  TriangleMesh m;
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * kPi * i / nu;
    // tread: grooves between blocks on the outer half of the section
    const bool groove = blocks > 0 && ((i * 2 * blocks) / nu) % 2 == 1;
    for (int j = 0; j < nv; ++j) {
      const double v = 2 * kPi * j / nv;
      const double outer = std::max(0.0, std::cos(v));
      const double a = a_m - (groove ? groove_m * std::pow(outer, 0.5) : 0.0);
      const double rho = R_m + a * std::cos(v);
      m.positions.push_back({rho * std::cos(u), b_m * std::sin(v), rho * std::sin(u)});
    }
  }
  const auto at = [&](int i, int j) { return u32((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  // orientation: flip when the enclosed volume comes out negative
  if (wheeltwin::mesh::signed_volume(m) < 0.0) {
    for (auto& f : m.faces) std::swap(f[1], f[2]);
  }
  return m;
}

TriangleMesh mirror_y(const TriangleMesh& in) {
  TriangleMesh m = in;
  for (auto& p : m.positions) p[1] = -p[1];
  for (auto& n : m.normals) n[1] = -n[1];
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

TriangleMesh scaled(const TriangleMesh& in, double s) {
  TriangleMesh m = in;
  for (auto& p : m.positions) p = mul(p, s);
  return m;
}

TriangleMesh to_y_up(const TriangleMesh& in) {
  TriangleMesh m = in;
  for (auto& p : m.positions) p = {p[0], p[2], -p[1]};
  for (auto& n : m.normals) n = {n[0], n[2], -n[1]};
  return m;
}

}  // namespace make_chair_assets
