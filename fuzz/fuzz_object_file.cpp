// libFuzzer target: an object data file, read as `[object] shape = polygon` ("x y" per
// line, resampled to 64 points) and as `shape = point_file` ("x y nx ny" per line).
// InputError is the expected answer to a bad file; anything else is a finding.

#include <algorithm>
#include <string_view>

#include "fuzz_common.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/object_spec.hpp"

namespace {

void check(const reachgrasp::Object& object) {
  // What make_object promises (object.hpp): >= 3 points, unit inward normals, finite.
  if (object.size() < 3 || object.points().size() != object.normals().size()) __builtin_trap();
  for (std::size_t k = 0; k < object.size(); ++k)
    if (!object.point(k).allFinite() || !(std::abs(object.normal(k).norm() - 1.0) <= 1e-6)) __builtin_trap();
  if (!(object.torque_scale() > 0)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reachgrasp_fuzz;
  if (size > kMaxInput) return -1;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (std::count(bytes.begin(), bytes.end(), '\n') > 10000) return -1;
  const auto file = write_file("object.txt", bytes);

  reachgrasp::ObjectSpec spec;
  spec.file = file;
  spec.origin = "fuzz";
  spec.given_keys = {"shape", "file"};

  spec.shape = "polygon";
  spec.points = 64;
  spec.given_keys.insert("points");
  try {
    const reachgrasp::Object object = reachgrasp::make_object(spec);
    if (object.size() != 64) __builtin_trap();
    check(object);
  } catch (const reachgrasp::InputError&) {
  }

  spec.shape = "point_file";
  spec.given_keys.erase("points");
  try {
    check(reachgrasp::make_object(spec));
  } catch (const reachgrasp::InputError&) {
  }
  return 0;
}
