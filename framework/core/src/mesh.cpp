#include "reachgrasp/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace reachgrasp {
namespace {

using Eigen::Index;
using Eigen::Vector3d;

Vector3d vertex(const TriangleMesh& mesh, std::uint32_t k) { return mesh.vertices.col(static_cast<Index>(k)); }

// Twice the area, along the outward normal of a counter-clockwise face.
Vector3d area_normal(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& f) {
  return (vertex(mesh, f[1]) - vertex(mesh, f[0])).cross(vertex(mesh, f[2]) - vertex(mesh, f[0]));
}

std::string edge_name(std::uint32_t a, std::uint32_t b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

// Per undirected edge (lower index first): its faces, and how many of them run it from
// the lower index to the higher.
struct EdgeUse {
  int faces = 0, upward = 0;
};

// Winds each face of a generated convex mesh centred on the origin so that its normal
// points away from the origin.
TriangleMesh outward(TriangleMesh mesh) {
  for (auto& f : mesh.faces) {
    const Vector3d centroid = (vertex(mesh, f[0]) + vertex(mesh, f[1]) + vertex(mesh, f[2])) / 3.0;
    if (area_normal(mesh, f).dot(centroid) < 0.0) std::swap(f[1], f[2]);
  }
  return mesh;
}

void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(what);
}

double signed_power(double x, double e) { return std::copysign(std::pow(std::abs(x), e), x); }

}  // namespace

std::optional<std::string> mesh_problem(const TriangleMesh& mesh) {
  const auto count = static_cast<std::size_t>(mesh.vertices.cols());
  if (mesh.faces.empty()) return "no face";
  for (std::size_t k = 0; k < count; ++k)
    if (!mesh.vertices.col(static_cast<Index>(k)).allFinite()) return "vertex " + std::to_string(k) + " is not finite";
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (const std::uint32_t k : mesh.faces[f])
      if (k >= count)
        return "face " + std::to_string(f) + ": vertex " + std::to_string(k) + " out of range (" +
               std::to_string(count) + " vertices)";
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> edges;
  std::vector<char> used(count, 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2] ||
        !(0.5 * area_normal(mesh, face).norm() > 1e-12 * size * size))
      return "face " + std::to_string(f) + " (" + std::to_string(face[0]) + ", " + std::to_string(face[1]) + ", " +
             std::to_string(face[2]) + ") is degenerate: a repeated vertex or no area";
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = face[e], b = face[(e + 1) % 3];
      EdgeUse& use = edges[{std::min(a, b), std::max(a, b)}];
      ++use.faces;
      use.upward += a < b;
      used[a] = 1;
    }
  }
  for (const auto& [edge, use] : edges) {
    if (use.faces == 1) return "open: " + edge_name(edge.first, edge.second) + " has one face";
    if (use.faces > 2)
      return "not manifold: " + edge_name(edge.first, edge.second) + " has " + std::to_string(use.faces) + " faces";
    if (use.upward != 1)
      return "inconsistent orientation: the two faces of " + edge_name(edge.first, edge.second) +
             " wind the same way along it";
  }
  for (std::size_t k = 0; k < count; ++k)
    if (!used[k]) return "vertex " + std::to_string(k) + " is in no face";
  double volume = 0.0;  // six times the enclosed volume
  for (const auto& face : mesh.faces) volume += vertex(mesh, face[0]).dot(vertex(mesh, face[1]).cross(vertex(mesh, face[2])));
  if (!(volume > 0.0)) return "faces wound inward (the enclosed volume is not positive): reverse them";
  return std::nullopt;
}

namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;  // lower index first

// Each undirected edge's faces, with whether the face runs it from the lower index up.
std::map<Edge, std::vector<std::pair<std::size_t, bool>>> edge_faces(const TriangleMesh& mesh) {
  std::map<Edge, std::vector<std::pair<std::size_t, bool>>> edges;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.faces[f][e], b = mesh.faces[f][(e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({f, a < b});
    }
  return edges;
}

// Step 1 of repair_mesh: each face's part, faces re-wound to agree breadth-first.
// Returns the number of faces re-wound; `part` gets each face's part.
std::size_t orient_parts(TriangleMesh& mesh, std::vector<std::size_t>& part) {
  const auto edges = edge_faces(mesh);
  const std::size_t count = mesh.faces.size();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  part.assign(count, kNone);
  std::vector<char> flip(count, 0);
  std::size_t flipped = 0, parts = 0;
  for (std::size_t first = 0; first < count; ++first) {
    if (part[first] != kNone) continue;
    std::vector<std::size_t> members{first};
    part[first] = parts;
    bool orientable = true;
    for (std::size_t next = 0; next < members.size(); ++next) {
      const std::size_t f = members[next];
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = mesh.faces[f][e], b = mesh.faces[f][(e + 1) % 3];
        const auto& users = edges.at({std::min(a, b), std::max(a, b)});
        if (users.size() != 2) continue;
        const bool up = (a < b) != static_cast<bool>(flip[f]);  // as f runs it once re-wound
        const auto [g, g_up] = users[0].first == f ? users[1] : users[0];
        const bool g_flip = g_up == up;  // the neighbour must run it the other way
        if (part[g] == kNone) {
          part[g] = parts;
          flip[g] = g_flip;
          members.push_back(g);
        } else if (static_cast<bool>(flip[g]) != g_flip) {
          orientable = false;
        }
      }
    }
    for (const std::size_t f : members) {
      if (!orientable) flip[f] = 0;
      if (!flip[f]) continue;
      std::swap(mesh.faces[f][1], mesh.faces[f][2]);
      ++flipped;
    }
    ++parts;
  }
  return flipped;
}

// Step 2: closes the boundary loops no longer than `longest`, each by a fan round a new
// vertex at its centroid, whose faces join the part of the loop's first face. Returns the
// closed loops' edge counts.
std::vector<std::size_t> close_holes(TriangleMesh& mesh, std::vector<std::size_t>& part, double longest) {
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, std::size_t>>> boundary;  // u -> (v, face) of u -> v
  for (const auto& [edge, users] : edge_faces(mesh)) {
    if (users.size() != 1) continue;
    const auto [f, up] = users[0];
    boundary[up ? edge.first : edge.second].push_back({up ? edge.second : edge.first, f});
  }
  std::vector<std::size_t> closed;
  std::vector<Vector3d> added;
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<std::size_t> parts;
  for (auto& [start, outgoing] : boundary) {
    while (!outgoing.empty()) {
      std::vector<std::pair<std::uint32_t, std::uint32_t>> loop;  // its edges u -> v
      std::uint32_t u = start;
      const std::size_t owner = part[outgoing.back().second];
      bool traced = true;
      do {
        auto& out = boundary[u];
        if (out.size() != 1 && u != start) traced = false;  // a vertex two holes share: ambiguous
        if (out.empty() || !traced) break;
        const std::uint32_t v = out.back().first;
        out.pop_back();
        loop.push_back({u, v});
        u = v;
      } while (u != start);
      if (!traced || u != start) continue;
      double perimeter = 0.0;
      Vector3d centroid = Vector3d::Zero();
      for (const auto& [a, b] : loop) {
        perimeter += (vertex(mesh, b) - vertex(mesh, a)).norm();
        centroid += vertex(mesh, a);
      }
      if (perimeter > longest) continue;
      const auto centre = static_cast<std::uint32_t>(mesh.vertices.cols() + static_cast<Index>(added.size()));
      added.push_back(centroid / static_cast<double>(loop.size()));
      for (const auto& [a, b] : loop) {
        faces.push_back({b, a, centre});
        parts.push_back(owner);
      }
      closed.push_back(loop.size());
    }
  }
  const Index old = mesh.vertices.cols();
  mesh.vertices.conservativeResize(3, old + static_cast<Index>(added.size()));
  for (std::size_t k = 0; k < added.size(); ++k) mesh.vertices.col(old + static_cast<Index>(k)) = added[k];
  mesh.faces.insert(mesh.faces.end(), faces.begin(), faces.end());
  part.insert(part.end(), parts.begin(), parts.end());
  return closed;
}

}  // namespace

std::vector<std::string> repair_mesh(TriangleMesh& mesh, const MeshRepair& options) {
  std::vector<std::string> notes;
  if (mesh.faces.empty() || mesh.vertices.cols() == 0 || !mesh.vertices.allFinite()) return notes;
  for (const auto& face : mesh.faces)
    for (const std::uint32_t k : face)
      if (k >= static_cast<std::size_t>(mesh.vertices.cols())) return notes;  // mesh_problem names it
  std::vector<std::size_t> part;
  if (const std::size_t flipped = orient_parts(mesh, part))
    notes.push_back("re-wound " + std::to_string(flipped) + " of " + std::to_string(mesh.faces.size()) +
                    " faces to agree with their neighbours");
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  const Index before = mesh.vertices.cols();
  if (options.max_hole > 0.0) {
    const std::vector<std::size_t> closed = close_holes(mesh, part, options.max_hole * size);
    if (!closed.empty()) {
      std::string sizes;
      for (const std::size_t edges : closed) sizes += (sizes.empty() ? "" : ", ") + std::to_string(edges);
      notes.push_back("closed " + std::to_string(closed.size()) + (closed.size() == 1 ? " hole" : " holes") + " (" +
                      sizes + " edges) by fans round new vertices " + std::to_string(before) +
                      (closed.size() > 1 ? ".." + std::to_string(mesh.vertices.cols() - 1) : ""));
    }
  }
  // 3. Each closed part wound outward: its volume, from one of its vertices (closed: the
  // same from any point). A part still open is left for mesh_problem.
  const std::size_t parts = part.empty() ? 0 : *std::max_element(part.begin(), part.end()) + 1;
  std::vector<char> open(parts, 0);
  for (const auto& [edge, users] : edge_faces(mesh))
    if (users.size() == 1) open[part[users[0].first]] = 1;
  std::vector<double> volume(parts, 0.0);
  std::vector<std::uint32_t> origin(parts, 0);
  std::vector<char> seen(parts, 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (!seen[part[f]]) origin[part[f]] = face[0], seen[part[f]] = 1;
    const Vector3d o = vertex(mesh, origin[part[f]]);
    volume[part[f]] += (vertex(mesh, face[0]) - o).dot((vertex(mesh, face[1]) - o).cross(vertex(mesh, face[2]) - o));
  }
  std::size_t reversed = 0;
  for (std::size_t p = 0; p < parts; ++p)
    if (open[p]) volume[p] = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (volume[part[f]] < 0.0) std::swap(mesh.faces[f][1], mesh.faces[f][2]);
  for (const double v : volume) reversed += v < 0.0;
  if (reversed > 0)
    notes.push_back(parts == 1 ? std::string("reversed every face: they were wound inward")
                               : "reversed " + std::to_string(reversed) + " of its " + std::to_string(parts) +
                                     " parts: they were wound inward");
  return notes;
}

ContactSurface mesh_surface(const TriangleMesh& mesh) {
  if (const auto problem = mesh_problem(mesh)) throw std::invalid_argument("mesh: " + *problem);
  const Index n = mesh.vertices.cols();
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, n);
  std::vector<std::vector<std::uint32_t>> neighbours(static_cast<std::size_t>(n));
  for (const auto& face : mesh.faces) {
    const Vector3d weighted = area_normal(mesh, face);
    for (int e = 0; e < 3; ++e) {
      normals.col(face[e]) -= weighted;
      neighbours[face[e]].push_back(face[(e + 1) % 3]);  // each edge once per direction: both ends list it
    }
  }
  for (Index k = 0; k < n; ++k) {
    const double norm = normals.col(k).norm();
    if (!(norm > 0.0)) throw std::invalid_argument("mesh: vertex " + std::to_string(k) + " has no normal: its faces cancel");
    normals.col(k) /= norm;
    auto& list = neighbours[static_cast<std::size_t>(k)];
    std::sort(list.begin(), list.end());
  }
  return ContactSurface(mesh.vertices, std::move(normals), neighbours);
}

Vector3d centre_of_mass(const TriangleMesh& mesh) {
  double volume = 0.0;  // six times
  Vector3d moment = Vector3d::Zero();
  for (const auto& face : mesh.faces) {
    const Vector3d a = vertex(mesh, face[0]), b = vertex(mesh, face[1]), c = vertex(mesh, face[2]);
    const double v = a.dot(b.cross(c));
    volume += v;
    moment += v * (a + b + c);  // the tetrahedron's centroid (a + b + c) / 4, weighted
  }
  return moment / (4.0 * volume);
}

TriangleMesh subdivide_mesh(TriangleMesh mesh, std::size_t vertices) {
  while (!mesh.faces.empty() && static_cast<std::size_t>(mesh.vertices.cols()) < vertices) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    std::vector<Vector3d> added;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto [it, fresh] = midpoints.try_emplace({std::min(a, b), std::max(a, b)}, 0);
      if (fresh) {
        it->second = static_cast<std::uint32_t>(mesh.vertices.cols() + static_cast<Index>(added.size()));
        added.push_back(0.5 * (vertex(mesh, a) + vertex(mesh, b)));
      }
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> faces;
    faces.reserve(4 * mesh.faces.size());
    for (const auto& [a, b, c] : mesh.faces) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      faces.insert(faces.end(), {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}});
    }
    const Index old = mesh.vertices.cols();
    mesh.vertices.conservativeResize(3, old + static_cast<Index>(added.size()));
    for (std::size_t k = 0; k < added.size(); ++k) mesh.vertices.col(old + static_cast<Index>(k)) = added[k];
    mesh.faces = std::move(faces);
  }
  return mesh;
}

TriangleMesh superquadric_mesh(const Vector3d& radii, double e1, double e2, std::size_t around, std::size_t along) {
  require(radii.allFinite() && radii.minCoeff() > 0.0, "superquadric_mesh: radii must be finite and > 0");
  require(e1 > 0.0 && e1 <= 2.0 && e2 > 0.0 && e2 <= 2.0, "superquadric_mesh: exponents must be in (0, 2]");
  require(around >= 3 && along >= 2, "superquadric_mesh: need around >= 3 and along >= 2");
  constexpr double kPi = std::numbers::pi;
  const std::size_t rings = along - 1;  // between the poles
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Index>(rings * around + 2));
  const auto at = [&](std::size_t ring, std::size_t meridian) {
    return static_cast<std::uint32_t>(ring * around + meridian % around);
  };
  for (std::size_t i = 0; i < rings; ++i) {
    const double eta = -kPi / 2 + kPi * static_cast<double>(i + 1) / static_cast<double>(along);
    for (std::size_t j = 0; j < around; ++j) {
      const double omega = 2 * kPi * static_cast<double>(j) / static_cast<double>(around);
      const double ring = signed_power(std::cos(eta), e1);
      mesh.vertices.col(at(i, j)) = Vector3d(radii.x() * ring * signed_power(std::cos(omega), e2),
                                             radii.y() * ring * signed_power(std::sin(omega), e2),
                                             radii.z() * signed_power(std::sin(eta), e1));
    }
  }
  const auto south = static_cast<std::uint32_t>(rings * around), north = south + 1;
  mesh.vertices.col(south) = Vector3d(0, 0, -radii.z());
  mesh.vertices.col(north) = Vector3d(0, 0, radii.z());
  for (std::size_t j = 0; j < around; ++j) {
    mesh.faces.push_back({south, at(0, j + 1), at(0, j)});
    mesh.faces.push_back({at(rings - 1, j), at(rings - 1, j + 1), north});
    for (std::size_t i = 0; i + 1 < rings; ++i) {
      mesh.faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.faces.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return outward(std::move(mesh));
}

TriangleMesh sphere_mesh(double radius, std::size_t around, std::size_t along) {
  return superquadric_mesh(Vector3d::Constant(radius), 1.0, 1.0, around, along);
}

TriangleMesh cylinder_mesh(double radius, double height, std::size_t around, std::size_t along) {
  require(std::isfinite(radius) && radius > 0.0 && std::isfinite(height) && height > 0.0,
          "cylinder_mesh: radius and height must be finite and > 0");
  require(around >= 3 && along >= 1, "cylinder_mesh: need around >= 3 and along >= 1");
  const std::size_t rings = along + 1;
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Index>(rings * around + 2));
  const auto at = [&](std::size_t ring, std::size_t j) { return static_cast<std::uint32_t>(ring * around + j % around); };
  for (std::size_t i = 0; i < rings; ++i)
    for (std::size_t j = 0; j < around; ++j) {
      const double omega = 2 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(around);
      mesh.vertices.col(at(i, j)) = Vector3d(radius * std::cos(omega), radius * std::sin(omega),
                                             height * (static_cast<double>(i) / static_cast<double>(along) - 0.5));
    }
  const auto bottom = static_cast<std::uint32_t>(rings * around), top = bottom + 1;
  mesh.vertices.col(bottom) = Vector3d(0, 0, -height / 2);
  mesh.vertices.col(top) = Vector3d(0, 0, height / 2);
  for (std::size_t j = 0; j < around; ++j) {
    mesh.faces.push_back({bottom, at(0, j), at(0, j + 1)});
    mesh.faces.push_back({top, at(along, j), at(along, j + 1)});
    for (std::size_t i = 0; i < along; ++i) {
      mesh.faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.faces.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return outward(std::move(mesh));
}

TriangleMesh box_mesh(const Vector3d& size, std::size_t per_edge) {
  require(size.allFinite() && size.minCoeff() > 0.0, "box_mesh: edge lengths must be finite and > 0");
  require(per_edge >= 1, "box_mesh: need per_edge >= 1");
  const auto m = static_cast<int>(per_edge);
  // Vertices on the grid {0..m}³ of the box's surface, one per grid point, so that the
  // faces share their edges' vertices exactly.
  std::map<std::array<int, 3>, std::uint32_t> index;
  std::vector<Vector3d> points;
  const auto id = [&](std::array<int, 3> g) {
    const auto [it, added] = index.try_emplace(g, static_cast<std::uint32_t>(points.size()));
    if (added) points.push_back(size.cwiseProduct(Vector3d(g[0], g[1], g[2]) / m - Vector3d::Constant(0.5)));
    return it->second;
  };
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {0, m})
      for (int u = 0; u < m; ++u)
        for (int v = 0; v < m; ++v) {
          const auto corner = [&](int du, int dv) {
            std::array<int, 3> g{};
            g[axis] = side;
            g[(axis + 1) % 3] = u + du;
            g[(axis + 2) % 3] = v + dv;
            return id(g);
          };
          const std::uint32_t a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
          mesh.faces.push_back({a, b, c});
          mesh.faces.push_back({a, c, d});
        }
  mesh.vertices.resize(3, static_cast<Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) mesh.vertices.col(static_cast<Index>(k)) = points[k];
  return outward(std::move(mesh));
}

}  // namespace reachgrasp
