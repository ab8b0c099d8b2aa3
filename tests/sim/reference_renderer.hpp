#pragma once
// The renderer written for clarity alone: every pixel's ray against every primitive of the scene,
// in the renderer's order (floor, stems, leaflets, tomatoes), a surface replacing what a pixel
// holds only when strictly nearer; no bounding boxes, rows or spans. Each primitive's pixel test
// is the one sim::render documents, in the same floating-point operations, so that the two agree
// bit for bit. Tests compare sim::render with it.

#include <agrimot/dataset/pinhole_camera.hpp>
#include <agrimot/sim/renderer.hpp>
#include <agrimot/sim/scene.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace agrimot::test {

/// A ray's hit: its depth t (camera-frame z) beyond the near plane, or none.
struct Hit {
  bool hit = false;
  double t = 0;
};

inline Hit hit_beyond_near(double t) { return {t > sim::detail::near_plane, t}; }

/// The pixel ray (x, y, 1) against the floor z = 0 (robot frame).
inline Hit floor_hit(const Eigen::Isometry3d& to_camera, double x, double y) {
  const Eigen::Vector3d n = to_camera.linear().col(2);
  const double np = n.dot(to_camera.translation());
  const double denom = n.x() * x + (n.y() * y + n.z());
  if (denom == 0) return {};
  return hit_beyond_near(np / denom);
}

/// The ray against the cylinder |t d − p0 − s w| = r, 0 <= s <= length.
inline Hit cylinder_hit(const sim::Cylinder& s, const Eigen::Isometry3d& to_camera, double x,
                        double y) {
  const Eigen::Vector3d p0 = to_camera * s.base;
  const Eigen::Vector3d w = to_camera.linear() * s.axis;
  const Eigen::Vector3d q = -p0 + p0.dot(w) * w;
  const double qq = q.squaredNorm() - s.radius * s.radius;
  const double pw = p0.dot(w);
  const double dw = x * w.x() + y * w.y() + w.z();
  const double a = x * x + y * y + 1 - dw * dw;
  if (a <= 0) return {};
  const double b = x * q.x() + y * q.y() + q.z();
  const double disc = b * b - a * qq;
  if (disc < 0) return {};
  const double t = (-b - std::sqrt(disc)) / a;
  if (t <= sim::detail::near_plane) return {};
  const double axial = t * dw - pw;
  if (axial < 0 || axial > s.length) return {};
  return {true, t};
}

/// The ray of pixel (row, col) against a leaflet. Along the pixel's row the ellipse's interior is
/// A x² + 2 B x + C <= 0; when A > 0 the pixel is inside when its column lies between the columns
/// of the two roots (as sim::render decides), otherwise when its own x satisfies the inequality.
inline Hit leaflet_hit(const sim::Leaflet& l, const Eigen::Isometry3d& to_camera,
                       const PinholeCamera& camera, int col, double x, double y) {
  const Eigen::Vector3d c = to_camera * l.center;
  const Eigen::Vector3d ea = to_camera.linear() * l.axis_a / l.a;
  const Eigen::Vector3d eb = to_camera.linear() * l.axis_b / l.b;
  const Eigen::Vector3d n = ea.cross(eb);
  const double nc = n.dot(c);
  const double ac = ea.dot(c);
  const double bc = eb.dot(c);
  const double D1 = n.x();
  const double D0 = n.y() * y + n.z();
  const double P1 = nc * ea.x() - ac * D1;
  const double P0 = nc * (ea.y() * y + ea.z()) - ac * D0;
  const double Q1 = nc * eb.x() - bc * D1;
  const double Q0 = nc * (eb.y() * y + eb.z()) - bc * D0;
  const double A = P1 * P1 + Q1 * Q1 - D1 * D1;
  const double B = P1 * P0 + Q1 * Q0 - D1 * D0;
  const double C = P0 * P0 + Q0 * Q0 - D0 * D0;
  if (A > 0) {
    const double disc = B * B - A * C;
    if (disc < 0) return {};
    const double root = std::sqrt(disc);
    const double first = std::ceil((-B - root) / A * camera.fx + camera.cx - 0.5);
    const double last = std::floor((-B + root) / A * camera.fx + camera.cx - 0.5);
    if (col < first || col > last) return {};
  } else if ((A * x + 2 * B) * x + C > 0) {
    return {};
  }
  const double denom = D1 * x + D0;
  if (denom == 0) return {};
  return hit_beyond_near(nc / denom);
}

/// The ray against a sphere: t (x, y, 1) with |t d − c| = r, the nearer root.
inline Hit fruit_hit(const sim::Fruit& f, const Eigen::Isometry3d& to_camera, double x, double y) {
  const Eigen::Vector3d c = to_camera * f.center;
  const double cc = c.squaredNorm() - f.radius * f.radius;
  const double a = (y * y + 1) + x * x;
  const double b = (y * c.y() + c.z()) + x * c.x();
  const double disc = b * b - a * cc;
  if (disc < 0) return {};
  return hit_beyond_near((b - std::sqrt(disc)) / a);
}

/// `scene` seen by `camera` at pose T_rob_cam (camera → robot), pixel by pixel.
inline sim::RenderedView reference_render(const sim::Scene& scene, const PinholeCamera& camera,
                                          const Eigen::Isometry3d& T_rob_cam) {
  sim::RenderedView view;
  view.width = camera.width;
  view.height = camera.height;
  const auto pixels = static_cast<std::size_t>(camera.width * camera.height);
  view.depth.assign(pixels, std::numeric_limits<float>::infinity());
  view.label.assign(pixels, sim::label_of(sim::Surface::nothing));
  view.silhouette.assign(scene.fruits.size(), 0);
  const Eigen::Isometry3d to_camera = T_rob_cam.inverse();
  for (int row = 0; row < camera.height; ++row) {
    for (int col = 0; col < camera.width; ++col) {
      const double x = (col + 0.5 - camera.cx) / camera.fx;
      const double y = (row + 0.5 - camera.cy) / camera.fy;
      const std::size_t i = view.index(row, col);
      const auto keep = [&](const Hit& h, std::int32_t label) {
        if (!h.hit) return;
        const auto z = static_cast<float>(h.t);
        if (z < view.depth[i]) {
          view.depth[i] = z;
          view.label[i] = label;
        }
      };
      if (scene.floor) keep(floor_hit(to_camera, x, y), sim::label_of(sim::Surface::floor));
      for (const sim::Cylinder& s : scene.stems) {
        keep(cylinder_hit(s, to_camera, x, y), sim::label_of(sim::Surface::stem));
      }
      for (const sim::Leaflet& l : scene.leaflets) {
        keep(leaflet_hit(l, to_camera, camera, col, x, y), sim::label_of(sim::Surface::leaf));
      }
      for (std::size_t f = 0; f < scene.fruits.size(); ++f) {
        const Hit h = fruit_hit(scene.fruits[f], to_camera, x, y);
        if (h.hit) ++view.silhouette[f];
        keep(h, static_cast<std::int32_t>(f));
      }
    }
  }
  return view;
}

}  // namespace agrimot::test
