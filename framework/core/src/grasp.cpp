#include "reachgrasp/grasp.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace reachgrasp {

Grasp::Grasp(std::initializer_list<std::size_t> contacts) {
  for (std::size_t c : contacts) push_back(c);
}

Grasp::Grasp(const std::vector<std::size_t>& contacts) {
  for (std::size_t c : contacts) push_back(c);
}

void Grasp::push_back(std::size_t contact) {
  if (size_ == kMaxFingers) throw std::length_error("Grasp: more than kMaxFingers contacts");
  if (contact > std::numeric_limits<std::uint32_t>::max()) throw std::out_of_range("Grasp: contact index too large");
  contacts_[size_++] = static_cast<std::uint32_t>(contact);
}

std::vector<std::size_t> Grasp::to_vector() const {
  return {contacts_.begin(), contacts_.begin() + static_cast<std::ptrdiff_t>(size_)};
}

Grasp Grasp::permuted(const std::vector<std::size_t>& assignment) const {
  Grasp out;
  for (std::size_t i = 0; i < assignment.size(); ++i) out.push_back(contacts_[assignment[i]]);
  return out;
}

std::string Grasp::to_string() const {
  std::ostringstream s;
  s << '(';
  for (std::size_t i = 0; i < size_; ++i) s << (i ? ", " : "") << contacts_[i];
  s << ')';
  return s.str();
}

bool operator==(const Grasp& a, const Grasp& b) {
  return a.size_ == b.size_ && std::equal(a.contacts_.begin(), a.contacts_.begin() + a.size_,
                                          b.contacts_.begin());
}

bool operator<(const Grasp& a, const Grasp& b) {
  return std::lexicographical_compare(a.contacts_.begin(), a.contacts_.begin() + a.size_,
                                      b.contacts_.begin(), b.contacts_.begin() + b.size_);
}

std::size_t GraspHash::operator()(const Grasp& grasp) const {
  std::size_t h = grasp.size();
  for (std::size_t i = 0; i < grasp.size(); ++i) h = h * 1000003u ^ grasp[i];
  return h;
}

CircularInterval::CircularInterval(std::size_t lo, std::size_t length, std::size_t ring_size)
    : lo_(lo), length_(length), ring_size_(ring_size) {
  if (ring_size == 0 || lo >= ring_size || length == 0 || length > ring_size)
    throw std::invalid_argument("CircularInterval: need lo < ring_size and 1 <= length <= ring_size");
}

CircularInterval CircularInterval::from_bounds(std::size_t lo, std::size_t hi, std::size_t ring_size) {
  return {lo, (hi + ring_size - lo) % ring_size + 1, ring_size};
}

ContactRegion::ContactRegion(const CircularInterval& interval)
    : interval_(interval), ends_{interval.lo(), interval.hi()}, surface_size_(interval.ring_size()) {}

ContactRegion::ContactRegion(std::vector<std::size_t> members, std::vector<std::size_t> representatives,
                             std::size_t surface_size, std::size_t first_direction)
    : members_(std::move(members)), sorted_(members_), representatives_(std::move(representatives)),
      first_direction_(first_direction == 0 ? static_cast<std::size_t>(-1) : first_direction),
      surface_size_(surface_size) {
  std::sort(sorted_.begin(), sorted_.end());
  if (sorted_.empty() || sorted_.back() >= surface_size ||
      std::adjacent_find(sorted_.begin(), sorted_.end()) != sorted_.end())
    throw std::invalid_argument("ContactRegion: need distinct members < surface_size, at least one");
  if (representatives_.empty() ||
      !std::all_of(representatives_.begin(), representatives_.end(), [&](std::size_t k) { return contains(k); }))
    throw std::invalid_argument("ContactRegion: need representatives among the members, at least one");
}

bool ContactRegion::contains(std::size_t k) const {
  if (interval_) return k < surface_size_ && interval_->contains(k);
  return std::binary_search(sorted_.begin(), sorted_.end(), k);
}

bool RegionSet::contains(const Grasp& grasp) const {
  if (grasp.size() != regions_.size()) return false;
  for (std::size_t i = 0; i < regions_.size(); ++i)
    if (!regions_[i].contains(grasp[i])) return false;
  return true;
}

double RegionSet::grasp_count() const {
  double count = 1.0;
  for (const auto& r : regions_) count *= static_cast<double>(r.size());
  return count;
}

void RegionSet::representatives(std::vector<Grasp>& out) const {
  out.clear();
  const std::size_t n = regions_.size();
  const bool two_directions = std::any_of(regions_.begin(), regions_.end(), [](const ContactRegion& region) {
    return region.representatives(0).size() < region.representatives().size();
  });
  for (int direction = 0; direction < (two_directions ? 2 : 1); ++direction) {
    const auto of = [&](std::size_t i) { return regions_[i].representatives(direction); };
    std::vector<std::size_t> choice(n, 0);
    for (;;) {
      Grasp grasp;
      for (std::size_t i = 0; i < n; ++i) grasp.push_back(of(i)[choice[i]]);
      if (direction == 0 || std::find(out.begin(), out.end(), grasp) == out.end()) out.push_back(grasp);
      std::size_t i = 0;
      for (; i < n && ++choice[i] == of(i).size(); ++i) choice[i] = 0;
      if (i == n) break;
    }
  }
}

}  // namespace reachgrasp
