#pragma once
/// \file
/// A z-buffer renderer of a Scene seen by a pinhole camera: per pixel the depth of the nearest
/// surface and what it is, plus each tomato's unoccluded silhouette size. Each primitive is
/// intersected exactly (ray against sphere, ellipse, cylinder, plane), only over the pixels of
/// its projected bounding box.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/sim/scene.hpp"

namespace agrimot {
namespace sim {

/// One rendered image. Pixel (row, col) looks along the ray through its centre
/// (col + 0.5, row + 0.5); its camera-frame point is depth · camera.ray(col + 0.5, row + 0.5).
struct RenderedView {
  int width = 0;
  int height = 0;
  /// Camera-frame z of the nearest surface, +infinity where the ray hits nothing.
  std::vector<float> depth;
  /// What the nearest surface is: a tomato's index in Scene::fruits (>= 0) or label_of(Surface).
  std::vector<std::int32_t> label;
  /// Per tomato of the scene: pixels its sphere covers, ignoring whatever lies in front of it.
  std::vector<int> silhouette;

  std::size_t index(int row, int col) const noexcept {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
};

namespace detail {

/// Surfaces nearer than this to the camera centre (metres, along z) are not drawn.
constexpr double near_plane = 0.02;

/// Pixels [col0, col1) × [row0, row1) of a primitive's projected bounding box.
struct PixelRect {
  int col0, col1, row0, row1;
  bool empty() const noexcept { return col0 >= col1 || row0 >= row1; }
};

/// The pixels whose centres fall inside the projection of the part of the camera-frame box
/// [lo, hi] beyond the near plane: the only pixels a primitive with that box draws.
///
/// They hold every pixel whose ray meets the primitive beyond the near plane: such a point lies in
/// the primitive's box (which contains it) and at z > near_plane (the draw functions test
/// t > near_plane), so in the box cut at the near plane, [lo, hi] with lo.z raised to near_plane.
/// The cut box lies in front of the camera, where the projection maps segments to segments, so its
/// image is the convex hull of its eight projected corners, inside their bounding rectangle. Where
/// the box is cut, the rectangle grows by one pixel on each side, so that a hit that rounding puts
/// outside the exact box (by a tiny fraction of a pixel) is still drawn, as a test of every pixel
/// would draw it.
inline PixelRect pixel_rect(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                            const PinholeCamera& camera) {
  if (hi.z() <= near_plane) return PixelRect{0, 0, 0, 0};
  const bool cut = lo.z() <= near_plane;
  const double z0 = cut ? near_plane : lo.z();
  double u0 = std::numeric_limits<double>::infinity();
  double u1 = -u0;
  double v0 = u0;
  double v1 = -u0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p((i & 1) != 0 ? hi.x() : lo.x(), (i & 2) != 0 ? hi.y() : lo.y(),
                            (i & 4) != 0 ? hi.z() : z0);
    const Eigen::Vector2d uv = camera.project(p);
    u0 = std::min(u0, uv.x());
    u1 = std::max(u1, uv.x());
    v0 = std::min(v0, uv.y());
    v1 = std::max(v1, uv.y());
  }
  const double margin = cut ? 1.0 : 0.0;
  const auto clamp_to = [](double x, int n) {
    return static_cast<int>(std::min(std::max(x, 0.0), static_cast<double>(n)));
  };
  // Pixel c's centre c + 0.5 lies in [u0, u1] for c in [ceil(u0 - 0.5), floor(u1 - 0.5)].
  return {clamp_to(std::ceil(u0 - 0.5 - margin), camera.width),
          clamp_to(std::floor(u1 - 0.5 + margin) + 1, camera.width),
          clamp_to(std::ceil(v0 - 0.5 - margin), camera.height),
          clamp_to(std::floor(v1 - 0.5 + margin) + 1, camera.height)};
}

/// The camera-frame axis-aligned box of a box given by centre and half extent in the robot frame.
inline void camera_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                       const Eigen::Isometry3d& to_camera, Eigen::Vector3d& lo,
                       Eigen::Vector3d& hi) {
  const Eigen::Vector3d c = to_camera * center;
  const Eigen::Vector3d h = to_camera.linear().cwiseAbs() * half;
  lo = c - h;
  hi = c + h;
}

/// Writes surface (t, label) at pixel i when it is nearer than what is there.
inline void write_depth(RenderedView& view, std::size_t i, double t, std::int32_t label) {
  const auto z = static_cast<float>(t);
  if (z < view.depth[i]) {
    view.depth[i] = z;
    view.label[i] = label;
  }
}

/// Precomputed ray directions (z = 1) of the pixel centres: x per column, y per row.
struct PixelRays {
  std::vector<double> x;
  std::vector<double> y;
  explicit PixelRays(const PinholeCamera& camera)
      : x(static_cast<std::size_t>(camera.width)), y(static_cast<std::size_t>(camera.height)) {
    for (int c = 0; c < camera.width; ++c) {
      x[static_cast<std::size_t>(c)] = (c + 0.5 - camera.cx) / camera.fx;
    }
    for (int r = 0; r < camera.height; ++r) {
      y[static_cast<std::size_t>(r)] = (r + 0.5 - camera.cy) / camera.fy;
    }
  }
};

/// Columns [col0, col1) whose ray direction x = (col + 0.5 − cx) / fx lies in [x0, x1].
inline void column_span(double x0, double x1, const PinholeCamera& camera, int& col0, int& col1) {
  const auto clamp_to = [&](double v) {
    return static_cast<int>(std::min(std::max(v, 0.0), static_cast<double>(camera.width)));
  };
  col0 = clamp_to(std::ceil(x0 * camera.fx + camera.cx - 0.5));
  col1 = clamp_to(std::floor(x1 * camera.fx + camera.cx - 0.5) + 1);
}

inline void draw_fruit(const Fruit& f, std::int32_t index, const Eigen::Isometry3d& to_camera,
                       const PinholeCamera& camera, const PixelRays& rays, RenderedView& view) {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  camera_box(f.center, Eigen::Vector3d::Constant(f.radius), to_camera, lo, hi);
  const PixelRect rect = pixel_rect(lo, hi, camera);
  const Eigen::Vector3d c = to_camera * f.center;
  const double cx = c.x();
  const double cy = c.y();
  const double cz = c.z();
  const double cc = c.squaredNorm() - f.radius * f.radius;
  int covered = 0;
  for (int row = rect.row0; row < rect.row1; ++row) {
    const double y = rays.y[static_cast<std::size_t>(row)];
    const double by = y * cy + cz;
    const double ay = y * y + 1;
    for (int col = rect.col0; col < rect.col1; ++col) {
      // Ray t (x, y, 1) against |p − c| = r: a t² − 2 b t + cc = 0.
      const double x = rays.x[static_cast<std::size_t>(col)];
      const double a = ay + x * x;
      const double b = by + x * cx;
      const double disc = b * b - a * cc;
      if (disc < 0) continue;
      const double t = (b - std::sqrt(disc)) / a;
      if (t <= near_plane) continue;
      ++covered;
      write_depth(view, view.index(row, col), t, index);
    }
  }
  view.silhouette[static_cast<std::size_t>(index)] = covered;
}

/// A leaflet row by row: along a row (ray y fixed, x varying) the ellipse's coordinates are
/// ratios of linear functions of x, so the covered columns are where a quadratic is <= 0.
inline void draw_leaflet(const Leaflet& l, const Eigen::Isometry3d& to_camera,
                         const PinholeCamera& camera, const PixelRays& rays, RenderedView& view) {
  const Eigen::Vector3d c = to_camera * l.center;
  const Eigen::Vector3d ea = to_camera.linear() * l.axis_a / l.a;  // q · ea = ellipse coordinate
  const Eigen::Vector3d eb = to_camera.linear() * l.axis_b / l.b;
  const Eigen::Vector3d ua = to_camera.linear() * l.axis_a * l.a;  // half axes, camera frame
  const Eigen::Vector3d ub = to_camera.linear() * l.axis_b * l.b;
  Eigen::Vector3d lo = c;
  Eigen::Vector3d hi = c;
  for (const double sa : {-1.0, 1.0}) {
    for (const double sb : {-1.0, 1.0}) {
      lo = lo.cwiseMin(c + sa * ua + sb * ub);
      hi = hi.cwiseMax(c + sa * ua + sb * ub);
    }
  }
  const PixelRect rect = pixel_rect(lo, hi, camera);
  const Eigen::Vector3d n = ea.cross(eb);
  const double nc = n.dot(c);
  const double ac = ea.dot(c);
  const double bc = eb.dot(c);
  for (int row = rect.row0; row < rect.row1; ++row) {
    const double y = rays.y[static_cast<std::size_t>(row)];
    // denom = n · d = D1 x + D0; t = nc / denom; (q · ea) denom = P1 x + P0, likewise Q for eb.
    const double D1 = n.x();
    const double D0 = n.y() * y + n.z();
    const double P1 = nc * ea.x() - ac * D1;
    const double P0 = nc * (ea.y() * y + ea.z()) - ac * D0;
    const double Q1 = nc * eb.x() - bc * D1;
    const double Q0 = nc * (eb.y() * y + eb.z()) - bc * D0;
    // Inside: (P1 x + P0)² + (Q1 x + Q0)² <= (D1 x + D0)², i.e. A x² + 2 B x + C <= 0.
    const double A = P1 * P1 + Q1 * Q1 - D1 * D1;
    const double B = P1 * P0 + Q1 * Q0 - D1 * D0;
    const double C = P0 * P0 + Q0 * Q0 - D0 * D0;
    int col0 = rect.col0;
    int col1 = rect.col1;
    if (A > 0) {
      const double disc = B * B - A * C;
      if (disc < 0) continue;
      const double root = std::sqrt(disc);
      column_span((-B - root) / A, (-B + root) / A, camera, col0, col1);
      col0 = std::max(col0, rect.col0);
      col1 = std::min(col1, rect.col1);
    }
    for (int col = col0; col < col1; ++col) {
      const double x = rays.x[static_cast<std::size_t>(col)];
      if (A <= 0 && (A * x + 2 * B) * x + C > 0) continue;  // unbounded conic: test each pixel
      const double denom = D1 * x + D0;
      if (denom == 0) continue;
      const double t = nc / denom;
      if (t > near_plane) write_depth(view, view.index(row, col), t, label_of(Surface::leaf));
    }
  }
}

inline void draw_cylinder(const Cylinder& s, const Eigen::Isometry3d& to_camera,
                          const PinholeCamera& camera, const PixelRays& rays, RenderedView& view) {
  const Eigen::Vector3d mid = s.base + 0.5 * s.length * s.axis;
  const Eigen::Vector3d half =
      (0.5 * s.length * s.axis).cwiseAbs() + Eigen::Vector3d::Constant(s.radius);
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  camera_box(mid, half, to_camera, lo, hi);
  const PixelRect rect = pixel_rect(lo, hi, camera);
  const Eigen::Vector3d p0 = to_camera * s.base;
  const Eigen::Vector3d w = to_camera.linear() * s.axis;
  const Eigen::Vector3d q = -p0 + p0.dot(w) * w;  // −p0 without its axial part: q ⟂ w
  const double qq = q.squaredNorm() - s.radius * s.radius;
  const double pw = p0.dot(w);
  for (int row = rect.row0; row < rect.row1; ++row) {
    const double y = rays.y[static_cast<std::size_t>(row)];
    for (int col = rect.col0; col < rect.col1; ++col) {
      // Ray t d, d = (x, y, 1): its part across the axis is m = d − (d · w) w, and
      // |t m + q|² = r² with |m|² = |d|² − (d · w)², m · q = d · q.
      const double x = rays.x[static_cast<std::size_t>(col)];
      const double dw = x * w.x() + y * w.y() + w.z();
      const double a = x * x + y * y + 1 - dw * dw;
      if (a <= 0) continue;
      const double b = x * q.x() + y * q.y() + q.z();
      const double disc = b * b - a * qq;
      if (disc < 0) continue;
      const double t = (-b - std::sqrt(disc)) / a;
      if (t <= near_plane) continue;
      const double axial = t * dw - pw;
      if (axial < 0 || axial > s.length) continue;
      write_depth(view, view.index(row, col), t, label_of(Surface::stem));
    }
  }
}

/// The floor row by row. A point t (x, y, 1) beyond the near plane needs t = np / denom > 0, so
/// denom of np's sign. Along a row, denom = n.x · x + d0 is monotone in the column, as computed:
/// x grows with the column, and rounding a product by a constant or a sum with a constant is
/// monotone. A row whose first and last columns both lack np's sign therefore has no such column,
/// and is skipped without changing a pixel; the rows below the horizon are drawn pixel by pixel.
inline void draw_floor(const Eigen::Isometry3d& to_camera, const PixelRays& rays,
                       RenderedView& view) {
  const Eigen::Vector3d n = to_camera.linear().col(2);  // robot +z in the camera frame
  const double np = n.dot(to_camera.translation());     // plane: n · p = n · origin
  if (np == 0 || view.width == 0) return;               // the camera lies in the floor's plane
  const auto in_front = [np](double denom) { return np > 0 ? denom > 0 : denom < 0; };
  for (int row = 0; row < view.height; ++row) {
    const double d0 = n.y() * rays.y[static_cast<std::size_t>(row)] + n.z();
    if (!in_front(n.x() * rays.x.front() + d0) && !in_front(n.x() * rays.x.back() + d0)) continue;
    for (int col = 0; col < view.width; ++col) {
      const double denom = n.x() * rays.x[static_cast<std::size_t>(col)] + d0;
      if (denom == 0) continue;
      const double t = np / denom;
      if (t > near_plane) write_depth(view, view.index(row, col), t, label_of(Surface::floor));
    }
  }
}

}  // namespace detail

/// Renders `scene` seen by `camera` at pose T_rob_cam (camera → robot). Throws InvalidArgument on
/// an invalid camera.
inline RenderedView render(const Scene& scene, const PinholeCamera& camera,
                           const Eigen::Isometry3d& T_rob_cam) {
  camera.check();
  RenderedView view;
  view.width = camera.width;
  view.height = camera.height;
  const std::size_t n =
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  view.depth.assign(n, std::numeric_limits<float>::infinity());
  view.label.assign(n, label_of(Surface::nothing));
  view.silhouette.assign(scene.fruits.size(), 0);
  const Eigen::Isometry3d to_camera = T_rob_cam.inverse();
  const detail::PixelRays rays(camera);
  if (scene.floor) detail::draw_floor(to_camera, rays, view);
  for (const Cylinder& s : scene.stems) detail::draw_cylinder(s, to_camera, camera, rays, view);
  for (const Leaflet& l : scene.leaflets) detail::draw_leaflet(l, to_camera, camera, rays, view);
  for (std::size_t i = 0; i < scene.fruits.size(); ++i) {
    detail::draw_fruit(scene.fruits[i], static_cast<std::int32_t>(i), to_camera, camera, rays,
                       view);
  }
  return view;
}

}  // namespace sim
}  // namespace agrimot
