// The mesh: index-based arrays of points, tetrahedra, triangles and edge
// segments (geogram style), with Netgen's face descriptors. Every stage that
// produces elements writes into this type; io/ writes and reads it, check/
// validates it.
//
// Conventions (all indices 0-based inside the program; writers convert):
// - Tet (a,b,c,d) is positively oriented: det[b-a, c-a, d-a] > 0.
//   (Netgen's .vol stores tets the other way round; the .vol writer swaps.)
// - Domains are numbered 1..n; 0 means "outside / no domain", as in Netgen.
// - 3D: a surface triangle (a,b,c) belongs to face descriptor `face`. Its
//   normal (b-a) x (c-a) points from the descriptor's domain_in to its
//   domain_out. This is Netgen's convention (checked against meshes saved by
//   Netgen 6.2: the triangles of the unit cube's faces, domin 1 domout 0,
//   have outward normals). So for domain k the triangles with domain_in == k
//   are outward oriented, those with domain_out == k inward.
// - 2D (dim == 2): points have z = 0, the triangles are the elements,
//   counterclockwise, and carry their domain number in `domain` (face = -1).
//   A segment (a,b) has domain `left` on its left (seen along a->b) and
//   `right` on its right; `index` is its boundary-condition number.
// - 3D segments: `index` is the edge number, `left`/`right` the face
//   descriptors (0-based) of the two faces meeting there (-1 if none).
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mg {

using Index = std::int32_t;
using Vec3 = std::array<double, 3>;

struct Tet {
  std::array<Index, 4> v;
  int domain = 1;
};

struct Triangle {
  std::array<Index, 3> v;
  Index face = -1;  // face descriptor (3D surface meshes)
  int domain = 0;   // domain number (2D meshes)
};

// identify closesurfaces (Netgen's prism layer): a side face of the layer
// is a quad strip. Quad (a,b,c,d) belongs to face descriptor `face`; its
// normal (b-a) x (d-a) points from domain_in to domain_out, as a
// triangle's. The layer's quads are planar: between planes
// parallelograms (two sides are the shift between the planes); between
// cylinders or spheres two radial segments in one plane (a wall holds the
// radial lines: a plane across or through the axis or centre).
struct Quad {
  std::array<Index, 4> v;
  Index face = -1;
};

// A prism: triangle (a,b,c) and its image (d,e,f) across the layer (d over a, e over b,
// f over c). Positively oriented: det[b-a, c-a, d-a] > 0 (Gmsh's order;
// the writers convert).
struct Prism {
  std::array<Index, 6> v;
  int domain = 1;
};

struct Segment {
  std::array<Index, 2> v;
  int index = 0;  // 3D: edge number; 2D: boundary-condition number
  int left = 0;   // 3D: face descriptor or -1; 2D: domain on the left
  int right = 0;  // 3D: face descriptor or -1; 2D: domain on the right
};

// Netgen's face descriptor: which surface a face lies on (0-based; the .vol
// file stores it 1-based), its boundary condition, and the domains on either
// side (see the orientation rule above). The colour (-col of a tlo) is
// optional and not part of the descriptor's identity.
struct FaceDescriptor {
  FaceDescriptor() = default;
  FaceDescriptor(int s, int b, int in, int out) : surface(s), bc(b), domain_in(in), domain_out(out) {}
  int surface = 0;
  int bc = 0;
  int domain_in = 0;
  int domain_out = 0;
  std::optional<std::array<double, 3>> colour;
};

class Mesh {
 public:
  explicit Mesh(int dim = 3) : dim_(dim) { assert(dim == 2 || dim == 3); }

  int dim() const { return dim_; }
  void set_dim(int d) { assert(d == 2 || d == 3); dim_ = d; }

  // --- points
  Index add_point(const Vec3& p) { points_.push_back(p); return Index(points_.size() - 1); }
  Index num_points() const { return Index(points_.size()); }
  const Vec3& point(Index i) const { assert(i >= 0 && i < num_points()); return points_[size_t(i)]; }
  Vec3& point(Index i) { assert(i >= 0 && i < num_points()); return points_[size_t(i)]; }
  const std::vector<Vec3>& points() const { return points_; }
  // Room for n points / tets in all (a stage that knows its counts saves the
  // doubling's slack, issue 8).
  void reserve_points(Index n) { points_.reserve(size_t(n)); }

  // --- volume elements
  Index add_tet(const Tet& t);
  Index num_tets() const { return Index(tets_.size()); }
  const Tet& tet(Index i) const { assert(i >= 0 && i < num_tets()); return tets_[size_t(i)]; }
  Tet& tet(Index i) { assert(i >= 0 && i < num_tets()); return tets_[size_t(i)]; }
  const std::vector<Tet>& tets() const { return tets_; }
  void reserve_tets(Index n) { tets_.reserve(size_t(n)); }
  void remove_tet(Index i) { assert(i >= 0 && i < num_tets()); tets_.erase(tets_.begin() + i); }

  // --- prisms (identify closesurfaces)
  Index add_prism(const Prism& p) { prisms_.push_back(p); return Index(prisms_.size() - 1); }
  Index num_prisms() const { return Index(prisms_.size()); }
  const Prism& prism(Index i) const { assert(i >= 0 && i < num_prisms()); return prisms_[size_t(i)]; }
  const std::vector<Prism>& prisms() const { return prisms_; }
  void clear_prisms() { prisms_.clear(); }

  // --- quads (3D surface elements, the side faces of a prism layer)
  Index add_quad(const Quad& q) { quads_.push_back(q); return Index(quads_.size() - 1); }
  Index num_quads() const { return Index(quads_.size()); }
  const Quad& quad(Index i) const { assert(i >= 0 && i < num_quads()); return quads_[size_t(i)]; }
  const std::vector<Quad>& quads() const { return quads_; }
  void clear_quads() { quads_.clear(); }

  // --- surface elements (3D) / elements (2D)
  Index add_triangle(const Triangle& t);
  Index num_triangles() const { return Index(triangles_.size()); }
  const Triangle& triangle(Index i) const { assert(i >= 0 && i < num_triangles()); return triangles_[size_t(i)]; }
  Triangle& triangle(Index i) { assert(i >= 0 && i < num_triangles()); return triangles_[size_t(i)]; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  void remove_triangle(Index i) { assert(i >= 0 && i < num_triangles()); triangles_.erase(triangles_.begin() + i); }

  // --- edge segments
  Index add_segment(const Segment& s);
  Index num_segments() const { return Index(segments_.size()); }
  const Segment& segment(Index i) const { assert(i >= 0 && i < num_segments()); return segments_[size_t(i)]; }
  Segment& segment(Index i) { assert(i >= 0 && i < num_segments()); return segments_[size_t(i)]; }
  const std::vector<Segment>& segments() const { return segments_; }

  // --- face descriptors
  Index add_face_descriptor(const FaceDescriptor& f) { faces_.push_back(f); return Index(faces_.size() - 1); }
  Index num_face_descriptors() const { return Index(faces_.size()); }
  const FaceDescriptor& face_descriptor(Index i) const { assert(i >= 0 && i < num_face_descriptors()); return faces_[size_t(i)]; }
  FaceDescriptor& face_descriptor(Index i) { assert(i >= 0 && i < num_face_descriptors()); return faces_[size_t(i)]; }
  // The descriptor equal to f, added if there is none yet.
  Index find_or_add_face_descriptor(const FaceDescriptor& f);

  // --- names (optional): domain number -> name (materials), bc number ->
  // name. A name belongs to a number, as in Netgen's .vol and Gmsh's
  // physical groups: every face with bc k carries bc_names[k].
  std::map<int, std::string> domain_names;
  std::map<int, std::string> bc_names;

  // --- identified points (Netgen's identify periodic): point a on the
  // first surface is point b on the second; `number` (1-based) is the
  // identification, whose type is identification_types[number - 1]
  // (Netgen's numbers: 2 = periodic).
  struct Identification {
    Index a = -1, b = -1;
    int number = 1;
  };
  std::vector<Identification> identifications;
  std::vector<int> identification_types;
  // The affine map of each identification (row-major 4x4, x_b = M x_a),
  // for Gmsh's $Periodic section; one per identification_types entry (all
  // zeros for a map that is not affine: closesurfaces between cones or tori).
  std::vector<std::array<double, 16>> identification_maps;

  // Largest domain number used by any element or descriptor (0 if none).
  int max_domain() const;
  // Bounding box of all points: {min, max}; both zero for an empty mesh.
  std::array<Vec3, 2> bounding_box() const;

 private:
  int dim_;
  std::vector<Vec3> points_;
  std::vector<Tet> tets_;
  std::vector<Triangle> triangles_;
  std::vector<Segment> segments_;
  std::vector<FaceDescriptor> faces_;
  std::vector<Prism> prisms_;
  std::vector<Quad> quads_;
};

}  // namespace mg
