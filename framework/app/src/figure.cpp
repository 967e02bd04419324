// The figure of a search result (figure.hpp): a hand-written SVG document, two panels
// (object plane; grasp space for two fingers), a legend and a caption.

#include "reachgrasp/figure.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/object.hpp"
#include "reachgrasp/problem.hpp"
#include "reachgrasp/search.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector2d;

constexpr double kPanel = 480.0;       // side of a panel, px
constexpr double kMargin = 40.0;       // around the document
constexpr double kGap = 90.0;          // between the panels: room for the u2 axis labels
constexpr double kTop = 48.0;          // room for the title
constexpr double kBelowPanels = 56.0;  // room for the u1 axis labels
constexpr double kLine = 18.0;         // caption line height
constexpr double kInset = 16.0;        // object panel: free border inside the frame
constexpr double kConeLength = 0.12;   // friction cone edges, fraction of the object size

constexpr std::array<const char*, 8> kFingerColours = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd",
                                                       "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
constexpr const char* kBoxColour = "#1f77b4";
constexpr const char* kHandColour = "#555555";

const char* finger_colour(std::size_t finger) { return kFingerColours[finger % kFingerColours.size()]; }

// A coordinate: 2 decimals, trailing zeros dropped, never "-0".
std::string num(double v) {
  if (!std::isfinite(v)) return "0";
  v = std::clamp(v, -1e9, 1e9);
  std::array<char, 32> buffer{};
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, 2);
  std::string s(buffer.data(), r.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

// A value in the caption: 4 significant digits ("0.1234", "1.5e-07", "inf").
std::string value(double v) {
  std::array<char, 32> buffer{};
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::general, 4);
  return std::string(buffer.data(), r.ptr);
}

// Text and attribute values.
std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string points_attribute(const std::vector<Vector2d>& pixels) {
  std::string out;
  for (const Vector2d& p : pixels) {
    if (!out.empty()) out += ' ';
    out += num(p.x()) + ',' + num(p.y());
  }
  return out;
}

// Object plane to pixels: equal scale on both axes, y up, a box of the plane centred in
// the panel.
struct PlaneView {
  double left = 0, top = 0;
  Vector2d centre = Vector2d::Zero();
  double scale = 1.0;
  Vector2d operator()(const Vector2d& p) const {
    return {left + 0.5 * kPanel + (p.x() - centre.x()) * scale, top + 0.5 * kPanel - (p.y() - centre.y()) * scale};
  }
};

// Grasp space to pixels: contact index u in [0, N] along an axis, origin bottom-left.
struct GraspView {
  double left = 0, top = 0, n = 1;
  double x(double u) const { return left + u * kPanel / n; }
  double y(double u) const { return top + kPanel - u * kPanel / n; }
};

struct Bounds {
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d hi = -lo;
  void add(const Vector2d& p) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double extent() const { return std::max(hi.x() - lo.x(), hi.y() - lo.y()); }
};

struct Cone {
  Vector2d apex, plus, minus;  // contact and the ends of its two edges
};

// Edges along (n ± μ t)/‖n ± μ t‖, t = n rotated by -90° (as WrenchModel).
Cone friction_cone(const Object& object, std::size_t k, double friction, double length) {
  const Vector2d& p = object.point(k);
  const Vector2d& n = object.normal(k);
  const Vector2d t(n.y(), -n.x());
  return {p, p + length * (n + friction * t).normalized(), p + length * (n - friction * t).normalized()};
}

// The stroke of an ICR: through its points, from halfway to the contour point before lo
// to halfway to the one after hi, so a one-point region still has a length. The whole
// contour is returned as it is (drawn closed).
std::vector<Vector2d> icr_path(const Object& object, const CircularInterval& region) {
  std::vector<Vector2d> path;
  if (region.length() == object.size()) {
    for (std::size_t i = 0; i < region.length(); ++i) path.push_back(object.point(region.at(i)));
    return path;
  }
  path.push_back(0.5 * (object.point(object.previous(region.lo())) + object.point(region.lo())));
  for (std::size_t i = 0; i < region.length(); ++i) path.push_back(object.point(region.at(i)));
  path.push_back(0.5 * (object.point(region.hi()) + object.point(object.next(region.hi()))));
  return path;
}

// The non-wrapping pieces [first, last] of a circular interval: one, or two when it
// wraps past N-1.
std::vector<std::pair<std::size_t, std::size_t>> pieces(const CircularInterval& region) {
  const std::size_t n = region.ring_size();
  if (region.lo() + region.length() <= n) return {{region.lo(), region.lo() + region.length() - 1}};
  return {{region.lo(), n - 1}, {0, region.hi()}};
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("render_figure_svg: " + what);
}

void check_grasp(const Grasp& grasp, std::size_t n, const std::string& what) {
  for (std::size_t i = 0; i < grasp.size(); ++i)
    require(grasp[i] < n, what + " " + grasp.to_string() + " has a contact outside 0.." + std::to_string(n - 1));
}

std::size_t finger_count_of(const SearchResult& result, const FigureOptions& options) {
  if (result.has_grasp) return result.grasp.size();
  if (!result.starts.empty()) return result.starts.front().size();
  if (!result.icrs.empty()) return result.icrs.front().regions.box.finger_count();
  if (!result.hand.fingertips.empty()) return result.hand.fingertips.size();
  return options.finger_names.size();
}

// A 3-D object drawn in orthographic projection: seen from azimuth 35°, elevation 25°
// (x right and towards the viewer, z up).
struct SpatialView {
  Eigen::Vector3d right, up, towards;  // the screen's axes, and the direction to the viewer
  Vector2d centre = Vector2d::Zero();
  double left = 0, top = 0, scale = 1.0;
  SpatialView() {
    const double azimuth = 35.0 * std::numbers::pi / 180, elevation = 25.0 * std::numbers::pi / 180;
    towards = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
    right = Eigen::Vector3d::UnitZ().cross(towards).normalized();
    up = towards.cross(right);
  }
  Vector2d plane(const Eigen::Vector3d& p) const { return {right.dot(p), up.dot(p)}; }
  Vector2d operator()(const Eigen::Vector3d& p) const {
    const Vector2d q = plane(p);
    return {left + 0.5 * kPanel + (q.x() - centre.x()) * scale, top + 0.5 * kPanel - (q.y() - centre.y()) * scale};
  }
};

// What is drawn of the object: a contour (the object plane), or a 3-D mesh (a projection).
struct Drawn {
  const ContactSurface& surface;
  const std::string& description;
  const Object* contour;         // planar
  const TriangleMesh* mesh;      // 3-D
  const SupportPlane* support;   // 3-D, the plane it stands on (or null)
};

class Figure {
 public:
  Figure(const Drawn& drawn, const SearchResult& result, const FigureOptions& options)
      : drawn_(drawn), result_(result), options_(options), fingers_(finger_count_of(result, options)) {
    const std::size_t n = drawn.surface.size();
    require(std::isfinite(options.friction) && options.friction >= 0,
            "friction " + value(options.friction) + ": expected a finite value >= 0");
    if (result.has_grasp) check_grasp(result.grasp, n, "grasp");
    for (const Grasp& start : result.starts) check_grasp(start, n, "start");
    for (std::size_t j = 0; j < result.icrs.size(); ++j)
      for (const ContactRegion& region : result.icrs[j].regions.box.regions()) {
        require(region.interval() != nullptr || !drawn.contour,
                "ICRS " + std::to_string(j + 1) + " has a region that is not an interval of the contour");
        require(region.surface_size() == n, "ICRS " + std::to_string(j + 1) + " has an interval of a ring of " +
                                                std::to_string(region.surface_size()) + " points, the object has " +
                                                std::to_string(n));
      }
    two_panels_ = fingers_ == 2 && drawn.contour;
    width_ = 2 * kMargin + kPanel + (two_panels_ ? kGap + kPanel : 0.0);
  }

  std::string render() {
    if (drawn_.contour) object_panel();
    else spatial_panel();
    if (two_panels_) grasp_space_panel();
    double y = kTop + kPanel + kBelowPanels;
    y = legend(y);
    y = caption(y + 10);
    const double height = y + kMargin / 2;

    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_) << "\" height=\"" << num(height)
        << "\" viewBox=\"0 0 " << num(width_) << ' ' << num(height)
        << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
        << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << num(width_) << "\" height=\"" << num(height)
        << "\" fill=\"#ffffff\"/>\n";
    if (!options_.title.empty())
      svg << "<text class=\"title\" x=\"" << num(kMargin) << "\" y=\"28\" font-size=\"15\" font-weight=\"bold\">"
          << escape(options_.title) << "</text>\n";
    svg << body_.str() << "</svg>\n";
    return svg.str();
  }

 private:
  std::string finger_name(std::size_t i) const {
    return i < options_.finger_names.size() ? options_.finger_names[i] : "finger " + std::to_string(i);
  }

  void text(double x, double y, std::string_view content, std::string_view attributes = "") {
    body_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << '"' << (attributes.empty() ? "" : " ") << attributes
          << '>' << escape(content) << "</text>\n";
  }

  void circle(const Vector2d& c, double r, std::string_view attributes) {
    body_ << "<circle " << attributes << " cx=\"" << num(c.x()) << "\" cy=\"" << num(c.y()) << "\" r=\"" << num(r)
          << "\"/>\n";
  }

  void line(const Vector2d& a, const Vector2d& b, std::string_view attributes) {
    body_ << "<line " << attributes << " x1=\"" << num(a.x()) << "\" y1=\"" << num(a.y()) << "\" x2=\""
          << num(b.x()) << "\" y2=\"" << num(b.y()) << "\"/>\n";
  }

  // A cross of half-size h px: a white halo under a coloured stroke.
  void cross(const Vector2d& c, double h, const char* colour, std::size_t finger) {
    std::ostringstream path;
    path << 'M' << num(c.x() - h) << ' ' << num(c.y() - h) << 'L' << num(c.x() + h) << ' ' << num(c.y() + h) << 'M'
         << num(c.x() - h) << ' ' << num(c.y() + h) << 'L' << num(c.x() + h) << ' ' << num(c.y() - h);
    const std::string d = path.str();
    body_ << "<g class=\"fingertip\" data-finger=\"" << finger << "\" fill=\"none\">\n"
          << "<path d=\"" << d << "\" stroke=\"#ffffff\" stroke-width=\"4\"/>\n"
          << "<path d=\"" << d << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n</g>\n";
  }

  // The mesh's faces that face the viewer, far first, shaded by their slant; the last ICRS's
  // regions as dots in their fingers' colours; the final contacts with their cones' edges
  // (drawn outside the object, where the finger comes from); the hand's links and tips.
  void spatial_panel() {
    const TriangleMesh& mesh = *drawn_.mesh;
    const ContactSurface& surface = drawn_.surface;
    const SearchResult& result = result_;
    SpatialView view;
    Bounds bounds;
    for (Eigen::Index k = 0; k < mesh.vertices.cols(); ++k) bounds.add(view.plane(mesh.vertices.col(k)));
    for (const Eigen::Vector3d& tip : result.hand.fingertips) bounds.add(view.plane(tip));
    for (const auto& link : result.hand.links)
      for (const Eigen::Vector3d& p : link) bounds.add(view.plane(p));
    // The support plane: the square on it, centred under the object, of 1.5 times the
    // object's largest extent on the plane.
    std::array<Eigen::Vector3d, 4> table;
    if (const SupportPlane* plane = drawn_.support) {
      const Eigen::Vector3d& up = plane->normal();
      const Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
      Bounds on_plane;
      for (Eigen::Index k = 0; k < mesh.vertices.cols(); ++k)
        on_plane.add({e1.dot(mesh.vertices.col(k)), e2.dot(mesh.vertices.col(k))});
      const Vector2d middle = 0.5 * (on_plane.lo + on_plane.hi);
      const double half = 0.75 * on_plane.extent();
      for (int c = 0; c < 4; ++c) {
        const Vector2d at = middle + half * Vector2d(c == 1 || c == 2 ? 1 : -1, c >= 2 ? 1 : -1);
        table[static_cast<std::size_t>(c)] = at.x() * e1 + at.y() * e2 - plane->offset() * up;
        bounds.add(view.plane(table[static_cast<std::size_t>(c)]));
      }
    }
    const double size = bounds.extent() > 0 ? bounds.extent() : 1.0;
    view.left = kMargin;
    view.top = kTop;
    view.centre = 0.5 * (bounds.lo + bounds.hi);
    view.scale = (kPanel - 2 * kInset) / size;
    body_ << "<g class=\"panel-object\">\n"
          << "<rect class=\"frame\" x=\"" << num(view.left) << "\" y=\"" << num(view.top) << "\" width=\""
          << num(kPanel) << "\" height=\"" << num(kPanel) << "\" fill=\"none\" stroke=\"#cccccc\"/>\n";

    if (drawn_.support)
      body_ << "<polygon class=\"support-plane\" fill=\"#c8b89a\" fill-opacity=\"0.5\" stroke=\"#a08c6a\" points=\""
            << points_attribute({view(table[0]), view(table[1]), view(table[2]), view(table[3])}) << "\"/>\n";

    std::vector<std::pair<double, std::size_t>> facing;  // depth, face
    const auto corner = [&](std::size_t f, int c) { return Eigen::Vector3d(mesh.vertices.col(mesh.faces[f][c])); };
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const Eigen::Vector3d normal = (corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0));
      if (normal.dot(view.towards) > 0) facing.emplace_back(view.towards.dot(corner(f, 0) + corner(f, 1) + corner(f, 2)), f);
    }
    std::sort(facing.begin(), facing.end());
    body_ << "<g class=\"mesh\" stroke-width=\"0.3\">\n";
    for (const auto& [depth, f] : facing) {
      const Eigen::Vector3d normal = (corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0)).normalized();
      const int grey = static_cast<int>(std::lround(150 + 95 * normal.dot(view.towards)));
      const std::string colour = "rgb(" + std::to_string(grey) + "," + std::to_string(grey) + "," + std::to_string(grey) + ")";
      body_ << "<polygon class=\"face\" fill=\"" << colour << "\" stroke=\"" << colour << "\" points=\""
            << points_attribute({view(corner(f, 0)), view(corner(f, 1)), view(corner(f, 2))}) << "\"/>\n";
    }
    body_ << "</g>\n";

    // A point is drawn where it faces the viewer (its outward normal, −n, towards it).
    const auto visible = [&](std::size_t k) { return -surface.normal(k).dot(view.towards) > 0; };
    if (!result.icrs.empty()) {
      const std::size_t j = result.icrs.size() - 1;
      const RegionSet& box = result.icrs[j].regions.box;
      body_ << "<g class=\"icrs\" fill-opacity=\"0.8\">\n";
      for (std::size_t i = 0; i < box.finger_count(); ++i) {
        body_ << "<g class=\"icr\" data-icrs=\"" << j + 1 << "\" data-finger=\"" << i << "\" fill=\""
              << finger_colour(i) << "\">\n";
        for (std::size_t m = 0; m < box.region(i).size(); ++m)
          if (const std::size_t k = box.region(i).at(m); visible(k)) circle(view(surface.point(k)), 2.2, "class=\"member\"");
        body_ << "</g>\n";
      }
      body_ << "</g>\n";
    }
    body_ << "<g class=\"hand\" stroke=\"" << kHandColour << "\" fill=\"none\">\n";
    for (const auto& link : result.hand.links) {
      std::vector<Vector2d> path;
      for (const Eigen::Vector3d& p : link)
        if (p.allFinite()) path.push_back(view(p));
      body_ << "<polyline class=\"link\" stroke-width=\"2.5\" stroke-opacity=\"0.8\" points=\"" << points_attribute(path)
            << "\"/>\n";
    }
    body_ << "</g>\n";
    if (result.has_grasp) {
      const double length = kConeLength * size, mu = std::min(options_.friction, 1e4);
      for (std::size_t i = 0; i < result.grasp.size(); ++i) {
        const std::size_t k = result.grasp[i];
        const Eigen::Vector3d p = surface.point(k), n = surface.normal(k), t = surface.tangent(k), b = n.cross(t);
        body_ << "<g class=\"cone\" data-finger=\"" << i << "\" stroke=\"" << finger_colour(i) << "\">\n";
        for (int e = 0; e < 8; ++e) {
          const double theta = 2 * std::numbers::pi * e / 8;
          const Eigen::Vector3d f = (n + mu * (std::cos(theta) * t + std::sin(theta) * b)).normalized();
          line(view(p), view(p - length * f), "class=\"cone-edge\" stroke-width=\"1.2\"");
        }
        body_ << "</g>\n";
        circle(view(p), 4.5, "class=\"contact\" data-finger=\"" + std::to_string(i) + "\" fill=\"" +
                                 finger_colour(i) + "\" stroke=\"#000000\"");
      }
    }
    for (std::size_t i = 0; i < result.hand.fingertips.size(); ++i)
      if (result.hand.fingertips[i].allFinite()) cross(view(result.hand.fingertips[i]), 5, finger_colour(i), i);
    body_ << "</g>\n";
  }

  void object_panel() {
    const Object& object = *drawn_.contour;
    const SearchResult& result = result_;
    Bounds object_bounds;
    for (const Vector2d& p : object.points()) object_bounds.add(p);
    const double object_size = object_bounds.extent() > 0 ? object_bounds.extent() : object.torque_scale();
    const double cone_length = kConeLength * object_size;

    std::vector<Cone> cones;
    if (result.has_grasp)
      for (std::size_t i = 0; i < result.grasp.size(); ++i)
        cones.push_back(friction_cone(object, result.grasp[i], options_.friction, cone_length));

    Bounds bounds = object_bounds;
    for (const Cone& cone : cones) bounds.add(cone.plus), bounds.add(cone.minus);
    for (const Eigen::Vector3d& tip : result.hand.fingertips) bounds.add(tip.head<2>());
    for (const auto& link : result.hand.links)
      for (const Eigen::Vector3d& p : link) bounds.add(p.head<2>());
    for (std::size_t k = 0; k < result.hand.bodies.size() && k < result.hand.body_poses.size(); ++k) {
      const CollisionBody& body = result.hand.bodies[k];
      const BodyPose& pose = result.hand.body_poses[k];
      const double reach = body.shape == BodyShape::box      ? body.half_extents.norm()
                           : body.shape == BodyShape::convex ? body.convex->radius()
                                                             : body.radius;
      for (const Eigen::Vector3d* p : {&pose.a, &pose.b})
        for (const Vector2d& corner : {Vector2d(-1, -1), Vector2d(1, 1)}) bounds.add(p->head<2>() + reach * corner);
    }

    PlaneView view;
    view.left = kMargin;
    view.top = kTop;
    view.centre = 0.5 * (bounds.lo + bounds.hi);
    view.scale = (kPanel - 2 * kInset) / (bounds.extent() > 0 ? bounds.extent() : 1.0);

    body_ << "<g class=\"panel-object\">\n"
          << "<rect class=\"frame\" x=\"" << num(view.left) << "\" y=\"" << num(view.top) << "\" width=\""
          << num(kPanel) << "\" height=\"" << num(kPanel) << "\" fill=\"none\" stroke=\"#cccccc\"/>\n";

    std::vector<Vector2d> contour;
    for (const Vector2d& p : object.points()) contour.push_back(view(p));
    body_ << "<polygon class=\"boundary\" points=\"" << points_attribute(contour)
          << "\" fill=\"#f2f2f2\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
    body_ << "<g class=\"points\" fill=\"#333333\">\n";
    for (const Vector2d& p : contour) circle(p, 1.2, "class=\"point\"");
    body_ << "</g>\n";

    // Every ICR of every ICRS, in generation order.
    body_ << "<g class=\"icrs\" fill=\"none\" stroke-width=\"7\" stroke-opacity=\"0.35\" stroke-linejoin=\"round\">\n";
    for (std::size_t j = 0; j < result.icrs.size(); ++j) {
      const RegionSet& box = result.icrs[j].regions.box;
      for (std::size_t i = 0; i < box.finger_count(); ++i) {
        std::vector<Vector2d> path = icr_path(object, *box.region(i).interval());
        for (Vector2d& p : path) p = view(p);
        const bool closed = box.region(i).size() == object.size();
        body_ << '<' << (closed ? "polygon" : "polyline") << " class=\"icr\" data-icrs=\"" << j + 1
              << "\" data-finger=\"" << i << "\" stroke=\"" << finger_colour(i) << "\" points=\""
              << points_attribute(path) << "\"/>\n";
      }
    }
    body_ << "</g>\n";

    // The hand, projected on the object plane.
    body_ << "<g class=\"hand\" stroke=\"" << kHandColour << "\" fill=\"" << kHandColour << "\">\n";
    for (const auto& link : result.hand.links) {
      std::vector<Vector2d> path;
      for (const Eigen::Vector3d& p : link)
        if (p.head<2>().allFinite()) path.push_back(view(p.head<2>()));
      body_ << "<polyline class=\"link\" fill=\"none\" stroke-width=\"2.5\" stroke-opacity=\"0.8\" "
               "stroke-linejoin=\"round\" points=\""
            << points_attribute(path) << "\"/>\n";
      for (const Vector2d& p : path) circle(p, 2.5, "class=\"joint\" stroke=\"none\"");
    }
    body_ << "</g>\n";

    bodies(view);

    for (std::size_t i = 0; i < cones.size(); ++i) {
      const Vector2d apex = view(cones[i].apex), plus = view(cones[i].plus), minus = view(cones[i].minus);
      body_ << "<g class=\"cone\" data-finger=\"" << i << "\" stroke=\"" << finger_colour(i) << "\">\n"
            << "<polygon class=\"cone-wedge\" points=\"" << points_attribute({apex, plus, minus})
            << "\" fill=\"" << finger_colour(i) << "\" fill-opacity=\"0.15\" stroke=\"none\"/>\n";
      line(apex, plus, "class=\"cone-edge\" stroke-width=\"1.5\"");
      line(apex, minus, "class=\"cone-edge\" stroke-width=\"1.5\"");
      body_ << "</g>\n";
    }

    // The first start: hollow circles, "#1" outside the object (along the outward normal).
    if (!result.starts.empty()) {
      const Grasp& start = result.starts.front();
      body_ << "<g class=\"first-start\">\n";
      for (std::size_t i = 0; i < start.size(); ++i) {
        const Vector2d c = view(object.point(start[i]));
        const Vector2d& n = object.normal(start[i]);
        circle(c, 6, "class=\"start\" data-finger=\"" + std::to_string(i) + "\" fill=\"none\" stroke=\"" +
                         finger_colour(i) + "\" stroke-width=\"2\"");
        const Vector2d label = c + 16 * Vector2d(-n.x(), n.y());
        text(label.x(), label.y(), "#1", "class=\"start-label\" text-anchor=\"middle\" dominant-baseline=\"central\"");
      }
      body_ << "</g>\n";
    }

    for (std::size_t i = 0; i < cones.size(); ++i)
      circle(view(cones[i].apex), 5,
             "class=\"contact\" data-finger=\"" + std::to_string(i) + "\" fill=\"" + finger_colour(i) +
                 "\" stroke=\"#000000\" stroke-width=\"1\"");

    for (std::size_t i = 0; i < result.hand.fingertips.size(); ++i)
      if (result.hand.fingertips[i].head<2>().allFinite())
        cross(view(result.hand.fingertips[i].head<2>()), 5, finger_colour(i), i);

    body_ << "</g>\n";
  }

  // The collision bodies projected on the object plane; a finger failing a check, or a
  // palm meeting the object, in red.
  void bodies(const PlaneView& view) {
    const HandConfiguration& hand = result_.hand;
    if (hand.bodies.empty() || hand.body_poses.size() != hand.bodies.size()) return;
    const ReachReport& reach = result_.ik.reach;
    body_ << "<g class=\"bodies\" fill=\"none\" stroke-linecap=\"round\">\n";
    for (std::size_t k = 0; k < hand.bodies.size(); ++k) {
      const CollisionBody& body = hand.bodies[k];
      const BodyPose& pose = hand.body_poses[k];
      const bool violation = body.finger >= 0 ? static_cast<std::size_t>(body.finger) < reach.finger_count &&
                                                    reach.fingers[static_cast<std::size_t>(body.finger)].failed
                                              : reach.palm_clearance < 0.0;
      const std::string colour = violation ? "#d62728" : "#7f7f7f";
      const std::string attributes = "class=\"body" + std::string(violation ? " violation" : "") +
                                     "\" data-body=\"" + escape(body.name) + "\" stroke=\"" + colour + "\"";
      const double scale = view.scale;
      switch (body.shape) {
        case BodyShape::sphere:
          circle(view(pose.a.head<2>()), body.radius * scale, attributes + " stroke-width=\"1.5\"");
          break;
        case BodyShape::capsule:
          line(view(pose.a.head<2>()), view(pose.b.head<2>()),
               attributes + " stroke-opacity=\"0.35\" stroke-width=\"" + num(2.0 * body.radius * scale) + "\"");
          break;
        case BodyShape::box: {
          body_ << "<g " << attributes << " stroke-width=\"1\">\n";
          const auto corner = [&](int bits) {
            Eigen::Vector3d local;
            for (int axis = 0; axis < 3; ++axis) local[axis] = (bits >> axis & 1 ? 1.0 : -1.0) * body.half_extents[axis];
            return view(Eigen::Vector3d(pose.a + pose.rotation * local).head<2>());
          };
          for (int bits = 0; bits < 8; ++bits)
            for (int axis = 0; axis < 3; ++axis)
              if (!(bits >> axis & 1)) line(corner(bits), corner(bits | 1 << axis), "class=\"box-edge\"");
          body_ << "</g>\n";
          break;
        }
        case BodyShape::convex: {
          body_ << "<g " << attributes << " stroke-width=\"1\">\n";
          const std::vector<Eigen::Vector3d>& vertices = body.convex->vertices();
          const auto at = [&](std::uint32_t v) { return view(Eigen::Vector3d(pose.a + pose.rotation * vertices[v]).head<2>()); };
          for (const ConvexBody::EdgeIndices& edge : body.convex->edges()) line(at(edge[0]), at(edge[1]), "class=\"convex-edge\"");
          body_ << "</g>\n";
          break;
        }
      }
    }
    body_ << "</g>\n";
  }

  void grasp_space_panel() {
    const SearchResult& result = result_;
    GraspView view;
    view.left = kMargin + kPanel + kGap;
    view.top = kTop;
    view.n = static_cast<double>(drawn_.surface.size());
    const double cell = kPanel / view.n;

    body_ << "<g class=\"panel-grasp-space\">\n"
          << "<rect class=\"frame\" x=\"" << num(view.left) << "\" y=\"" << num(view.top) << "\" width=\""
          << num(kPanel) << "\" height=\"" << num(kPanel) << "\" fill=\"#ffffff\" stroke=\"#333333\"/>\n";

    body_ << "<g class=\"boxes\" fill=\"" << kBoxColour << "\" fill-opacity=\"0.08\" stroke=\"" << kBoxColour
          << "\" stroke-width=\"1\">\n";
    for (std::size_t j = 0; j < result.icrs.size(); ++j) {
      const RegionSet& box = result.icrs[j].regions.box;
      if (box.finger_count() != 2) continue;
      const std::string number = std::to_string(j + 1);
      for (const auto& [u1_first, u1_last] : pieces(*box.region(0).interval()))
        for (const auto& [u2_first, u2_last] : pieces(*box.region(1).interval())) {
          const double x = view.x(static_cast<double>(u1_first));
          const double y = view.y(static_cast<double>(u2_last + 1));
          const double w = static_cast<double>(u1_last + 1 - u1_first) * cell;
          const double h = static_cast<double>(u2_last + 1 - u2_first) * cell;
          body_ << "<rect class=\"box\" data-box=\"" << number << "\" x=\"" << num(x) << "\" y=\"" << num(y)
                << "\" width=\"" << num(w) << "\" height=\"" << num(h) << "\"/>\n";
          text(x + w / 2, y + h / 2, number,
               "class=\"box-label\" data-box=\"" + number +
                   "\" font-size=\"10\" fill=\"#000000\" fill-opacity=\"1\" stroke=\"none\" text-anchor=\"middle\" "
                   "dominant-baseline=\"central\"");
        }
    }
    body_ << "</g>\n";

    const auto centre = [&](const Grasp& g) {
      return Vector2d(view.x(static_cast<double>(g[0]) + 0.5), view.y(static_cast<double>(g[1]) + 0.5));
    };
    if (!result.starts.empty() && result.starts.front().size() == 2) {
      const Vector2d c = centre(result.starts.front());
      circle(c, 6, "class=\"start\" fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"");
      text(c.x() + 9, c.y() - 9, "#1", "class=\"start-label\"");
    }
    if (result.has_grasp && result.grasp.size() == 2)
      circle(centre(result.grasp), 4, "class=\"final-grasp\" fill=\"#000000\"");

    // Axes: ticks at 0, N/4, N/2, 3N/4, N; u1 horizontal, u2 vertical.
    body_ << "<g class=\"axes\" stroke=\"#333333\">\n";
    const double bottom = view.top + kPanel;
    for (int q = 0; q <= 4; ++q) {
      const double u = view.n * q / 4.0;
      const std::string label = value(u);
      line({view.x(u), bottom}, {view.x(u), bottom + 5}, "class=\"tick\"");
      text(view.x(u), bottom + 18, label, "class=\"tick-label\" stroke=\"none\" text-anchor=\"middle\"");
      line({view.left - 5, view.y(u)}, {view.left, view.y(u)}, "class=\"tick\"");
      text(view.left - 8, view.y(u), label,
           "class=\"tick-label\" stroke=\"none\" text-anchor=\"end\" dominant-baseline=\"central\"");
    }
    const double mid_x = view.left + kPanel / 2, mid_y = view.top + kPanel / 2;
    text(mid_x, bottom + 36, "u1: contact of " + finger_name(0),
         "class=\"axis-label\" stroke=\"none\" text-anchor=\"middle\"");
    const double label_x = view.left - 48;
    text(label_x, mid_y, "u2: contact of " + finger_name(1),
         "class=\"axis-label\" stroke=\"none\" text-anchor=\"middle\" transform=\"rotate(-90 " + num(label_x) + ' ' +
             num(mid_y) + ")\"");
    body_ << "</g>\n</g>\n";
  }

  // One row (wrapping when full) of entries: each finger's colour and name, then the
  // symbols. Returns the y below it.
  double legend(double y) {
    body_ << "<g class=\"legend\">\n";
    double x = kMargin;
    const auto entry = [&](const std::string& label, const auto& draw_symbol) {
      const double width = 26 + 6.5 * static_cast<double>(label.size()) + 18;
      if (x > kMargin && x + width > width_ - kMargin) x = kMargin, y += kLine;
      draw_symbol(Vector2d(x + 9, y - 4));
      text(x + 24, y, label);
      x += width;
    };
    for (std::size_t i = 0; i < fingers_; ++i)
      entry(finger_name(i), [&](const Vector2d& c) {
        body_ << "<rect class=\"swatch\" data-finger=\"" << i << "\" x=\"" << num(c.x() - 9) << "\" y=\""
              << num(c.y() - 4) << "\" width=\"18\" height=\"8\" fill=\"" << finger_colour(i)
              << "\" fill-opacity=\"0.6\"/>\n";
      });
    entry("first start (#1)", [&](const Vector2d& c) {
      circle(c, 5, "fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"");
    });
    entry("final contact, friction cone", [&](const Vector2d& c) { circle(c, 4.5, "fill=\"#000000\""); });
    entry("fingertip", [&](const Vector2d& c) {
      body_ << "<path d=\"M" << num(c.x() - 4) << ' ' << num(c.y() - 4) << "L" << num(c.x() + 4) << ' '
            << num(c.y() + 4) << "M" << num(c.x() - 4) << ' ' << num(c.y() + 4) << "L" << num(c.x() + 4) << ' '
            << num(c.y() - 4) << "\" stroke=\"#000000\" stroke-width=\"2\"/>\n";
    });
    entry("hand", [&](const Vector2d& c) {
      line(c - Vector2d(9, 0), c + Vector2d(9, 0), "stroke=\"" + std::string(kHandColour) + "\" stroke-width=\"2.5\"");
    });
    body_ << "</g>\n";
    return y + kLine;
  }

  // Status, contacts, R, ε, ICRS; returns the y below it.
  double caption(double y) {
    const SearchResult& result = result_;
    std::vector<std::string> lines;
    lines.push_back("status: " + std::string(to_string(result.status)) +
                    (result.message.empty() ? "" : " (" + result.message + ")"));
    if (result.has_grasp) {
      std::string contacts = "contacts: " + result.grasp.to_string();
      if (result.status != SearchStatus::found) contacts += ", the cheapest grasp evaluated";
      lines.push_back(contacts);
      lines.push_back("R = " + value(result.ik.cost) + ", ε = " + value(result.quality.epsilon) + " (" +
                      to_string(result.quality.status) + ")");
      const std::string failed = result.ik.reach.failures();
      lines.push_back(failed.empty() ? "reachability checks: none fails" : "reachability checks failed: " + failed);
    } else {
      lines.push_back("contacts: none");
    }
    std::string search = "ICRS: " + std::to_string(result.icrs.size()) +
                         ", iterations: " + std::to_string(result.iterations) +
                         ", evaluations: " + std::to_string(result.evaluations) +
                         ", starts: " + std::to_string(result.starts.size());
    if (!result.starts.empty()) search += ", first start #1: " + result.starts.front().to_string();
    lines.push_back(search);
    lines.push_back("object: " + drawn_.description + ", N = " + std::to_string(drawn_.surface.size()) +
                    ", μ = " + value(options_.friction));
    if (options_.thickness > 0)
      lines.push_back("solid: a prism " + value(options_.thickness) + " thick, the contour its cross-section at the contacts");

    body_ << "<g class=\"caption\">\n";
    for (const std::string& line : lines) {
      y += kLine;
      text(kMargin, y, line);
    }
    body_ << "</g>\n";
    return y;
  }

  const Drawn& drawn_;
  const SearchResult& result_;
  const FigureOptions& options_;
  std::size_t fingers_;
  bool two_panels_ = false;
  double width_ = 0;
  std::ostringstream body_;
};

}  // namespace

std::string render_figure_svg(const Object& object, const SearchResult& result, const FigureOptions& options) {
  return Figure({object.surface(), object.description(), &object, nullptr, nullptr}, result, options).render();
}

std::string render_figure_svg(const GraspProblem& problem, const SearchResult& result, FigureOptions options) {
  if (const PlanarProblem* planar = problem.planar()) {
    options.thickness = planar->solid()->thickness();
    return render_figure_svg(planar->object(), result, options);
  }
  return Figure({problem.surface(), problem.description(), nullptr, problem.mesh(), problem.support()}, result, options)
      .render();
}

}  // namespace reachgrasp
