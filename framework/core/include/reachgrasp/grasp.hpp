#pragma once
// Grasps, contact regions and region sets (boxes) of grasp space (DESIGN §1.1, §1.4).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace reachgrasp {

// Most fingers a grasp may have. Fixed so that a Grasp lives on the stack.
inline constexpr std::size_t kMaxFingers = 8;

// A point of grasp space: one contact index per finger, in finger order.
// Indices refer to the boundary points of an Object (circular, 0..N-1).
class Grasp {
 public:
  Grasp() = default;
  Grasp(std::initializer_list<std::size_t> contacts);
  explicit Grasp(const std::vector<std::size_t>& contacts);

  std::size_t size() const { return size_; }
  std::size_t operator[](std::size_t finger) const { return contacts_[finger]; }
  void set(std::size_t finger, std::size_t contact) { contacts_[finger] = static_cast<std::uint32_t>(contact); }
  void push_back(std::size_t contact);
  std::vector<std::size_t> to_vector() const;
  // The grasp with finger i taking contact (*this)[assignment[i]].
  Grasp permuted(const std::vector<std::size_t>& assignment) const;
  std::string to_string() const;  // "(12, 140)"

  friend bool operator==(const Grasp& a, const Grasp& b);
  friend bool operator<(const Grasp& a, const Grasp& b);  // lexicographic

 private:
  std::array<std::uint32_t, kMaxFingers> contacts_{};
  std::size_t size_ = 0;
};

struct GraspHash {
  std::size_t operator()(const Grasp& grasp) const;
};

// A contiguous run of boundary indices walked forward from `lo` to `hi`, wrapping
// past N-1 to 0. `length` is the number of indices in it (1..N). When length == N the
// interval is the whole contour and hi == lo - 1 (mod N).
class CircularInterval {
 public:
  CircularInterval(std::size_t lo, std::size_t length, std::size_t ring_size);
  // The interval from lo to hi inclusive, walking forward.
  static CircularInterval from_bounds(std::size_t lo, std::size_t hi, std::size_t ring_size);

  std::size_t lo() const { return lo_; }
  std::size_t hi() const { return (lo_ + length_ - 1) % ring_size_; }
  std::size_t length() const { return length_; }
  std::size_t ring_size() const { return ring_size_; }
  // k in 0..N-1.
  bool contains(std::size_t k) const { return (k >= lo_ ? k - lo_ : k + ring_size_ - lo_) < length_; }
  // The index `offset` steps forward from lo, 0 <= offset < length.
  std::size_t at(std::size_t offset) const { return (lo_ + offset) % ring_size_; }

  friend bool operator==(const CircularInterval&, const CircularInterval&) = default;

 private:
  std::size_t lo_;
  std::size_t length_;
  std::size_t ring_size_;
};

// The contacts one finger may take: a set of contact indices of a surface of N contacts,
// in an order (at(), what samplers walk), with representatives (what the walk evaluates
// as the region set's vertices, DESIGN §1.6). A contour region is a circular interval:
// its order runs from lo to hi and its representatives are lo and hi (one, for a region
// of one contact). Any other set (a mesh region, later) gives its members and
// representatives.
class ContactRegion {
 public:
  ContactRegion(const CircularInterval& interval);  // implicit: a contour's regions are intervals
  // members: distinct, each < surface_size, not empty, in the order at() gives them;
  // representatives: members, not empty (std::invalid_argument else). When they lie along
  // two directions (a region on a surface), the first `first_direction` lie along the
  // first and the rest along the second; by default all along one.
  ContactRegion(std::vector<std::size_t> members, std::vector<std::size_t> representatives, std::size_t surface_size,
                std::size_t first_direction = static_cast<std::size_t>(-1));

  std::size_t size() const { return interval_ ? interval_->length() : members_.size(); }
  std::size_t surface_size() const { return surface_size_; }
  // The member `offset` steps along the order, 0 <= offset < size().
  std::size_t at(std::size_t offset) const { return interval_ ? interval_->at(offset) : members_[offset]; }
  bool contains(std::size_t k) const;
  std::span<const std::size_t> representatives() const {
    if (interval_) return {ends_.data(), interval_->length() > 1 ? 2u : 1u};
    return representatives_;
  }
  // Those along direction 0 or 1; a region whose representatives lie along one direction
  // gives them all for both.
  std::span<const std::size_t> representatives(int direction) const {
    const std::span<const std::size_t> all = representatives();
    if (first_direction_ >= all.size()) return all;
    return direction == 0 ? all.first(first_direction_) : all.subspan(first_direction_);
  }
  // The interval of a contour region (result.json's [lo, hi], figures); null otherwise.
  const CircularInterval* interval() const { return interval_ ? &*interval_ : nullptr; }

  friend bool operator==(const ContactRegion&, const ContactRegion&) = default;

 private:
  std::optional<CircularInterval> interval_;
  std::vector<std::size_t> members_;  // not for intervals
  std::vector<std::size_t> sorted_;   // members_, sorted: contains()
  std::vector<std::size_t> representatives_;  // not for intervals: theirs are ends_
  std::size_t first_direction_ = static_cast<std::size_t>(-1);
  std::array<std::size_t, 2> ends_{};          // an interval's lo and hi
  std::size_t surface_size_ = 0;
};

// A product set of grasp space, one contact region per finger (the paper's box): every
// grasp taking one contact from each region belongs to it.
class RegionSet {
 public:
  RegionSet() = default;
  explicit RegionSet(std::vector<ContactRegion> regions) : regions_(std::move(regions)) {}

  std::size_t finger_count() const { return regions_.size(); }
  const ContactRegion& region(std::size_t finger) const { return regions_[finger]; }
  const std::vector<ContactRegion>& regions() const { return regions_; }
  bool contains(const Grasp& grasp) const;
  // Number of grasps in the set (product of the region sizes).
  double grasp_count() const;
  // The grasps of representatives: every combination of the regions' representatives,
  // finger 0 varying fastest, each region's in its order. For contour regions, the
  // distinct corners of the box, at most 2^n, lo before hi. When regions have
  // representatives along two directions (surface regions), the combinations of those
  // along the first direction, then of those along the second: the corners of the box's
  // two principal sections, at most 2 · 2^n, not the 4^n of every mix.
  void representatives(std::vector<Grasp>& out) const;

 private:
  std::vector<ContactRegion> regions_;
};

}  // namespace reachgrasp
