// The 3-D view (view.html, viewer.hpp) in a real browser: Debian's chromium, headless,
// WebGL by SwiftShader. The page loads with no error (its own record of window errors and
// console.error, read from the DOM chromium dumps once the page has run), draws the object
// (a screenshot, decoded here, that is not blank), and the data it embeds is the
// result.json the run wrote, as is what it reports having drawn.
#include <cstdlib>
#include <ostream>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The text between `open` and the next `close` after it, or "".
std::string between(const std::string& text, const std::string& open, const std::string& close) {
  const std::size_t begin = text.find(open);
  if (begin == std::string::npos) return "";
  const std::size_t end = text.find(close, begin + open.size());
  return end == std::string::npos ? "" : text.substr(begin + open.size(), end - begin - open.size());
}

// chromium, headless, on a file: its standard output (the DOM or nothing).
std::string chromium(const std::vector<std::string>& args, const fs::path& page) {
  std::string line = "timeout 120 chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader "
                     "--window-size=800,600 --virtual-time-budget=5000";
  for (const std::string& arg : args) line += " " + quote(arg);
  const fs::path out = page.parent_path() / "chromium.out";
  line += " " + quote("file://" + page.string()) + " >" + quote(out.string()) + " 2>/dev/null";
  EXPECT_EQ(std::system(line.c_str()), 0) << line;
  return read_file(out);
}

// The RGB(A) pixels of an 8-bit, non-interlaced PNG: zlib's inflate, then the five row
// filters undone (PNG specification, section 9).
std::vector<std::vector<unsigned char>> png_pixels(const std::string& png, int& channels) {
  std::size_t at = 8;
  std::string idat;
  int width = 0, height = 0;
  channels = 0;
  while (at + 8 <= png.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(png[k]); };
    const std::size_t length = (std::size_t{byte(at)} << 24) | (byte(at + 1) << 16) | (byte(at + 2) << 8) | byte(at + 3);
    const std::string type = png.substr(at + 4, 4);
    if (type == "IHDR") {
      width = (byte(at + 8) << 24) | (byte(at + 9) << 16) | (byte(at + 10) << 8) | byte(at + 11);
      height = (byte(at + 12) << 24) | (byte(at + 13) << 16) | (byte(at + 14) << 8) | byte(at + 15);
      EXPECT_EQ(byte(at + 16), 8) << "bit depth";
      channels = byte(at + 17) == 6 ? 4 : byte(at + 17) == 2 ? 3 : 0;
    }
    if (type == "IDAT") idat += png.substr(at + 8, length);
    at += 12 + length;
  }
  std::vector<std::vector<unsigned char>> rows;
  if (channels == 0 || width <= 0 || height <= 0) return rows;
  const std::size_t stride = static_cast<std::size_t>(width) * channels;
  std::vector<unsigned char> raw((stride + 1) * height);
  uLongf size = raw.size();
  EXPECT_EQ(uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()), Z_OK);
  std::vector<unsigned char> previous(stride, 0);
  for (int y = 0; y < height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    std::vector<unsigned char> row(raw.begin() + y * (stride + 1) + 1, raw.begin() + (y + 1) * (stride + 1));
    for (std::size_t x = 0; x < stride; ++x) {
      const int left = x >= static_cast<std::size_t>(channels) ? row[x - channels] : 0, up = previous[x];
      const int corner = x >= static_cast<std::size_t>(channels) ? previous[x - channels] : 0;
      int add = 0;
      if (filter == 1) add = left;
      if (filter == 2) add = up;
      if (filter == 3) add = (left + up) / 2;
      if (filter == 4) {
        const int p = left + up - corner, pa = std::abs(p - left), pb = std::abs(p - up), pc = std::abs(p - corner);
        add = pa <= pb && pa <= pc ? left : pb <= pc ? up : corner;
      }
      row[x] = static_cast<unsigned char>(row[x] + add);
    }
    rows.push_back(row);
    previous = row;
  }
  return rows;
}

// A run whose page is drawn: free fingertips (regions, no bodies); the SAH (capsules,
// spheres and its palm box), given as its start a grasp it reaches, so that the page, not
// the walk, is what the case costs; the Barrett (convex links) from its file's own start
// (a walk of 5 ICRS, 0.3 s, whose last regions face the camera); free fingertips on a
// table (the support plane drawn under the sphere).
struct ViewCase {
  std::string experiment;
  std::vector<std::string> overrides;
};
void PrintTo(const ViewCase& c, std::ostream* os) { *os << c.experiment; }

class Viewer : public ::testing::TestWithParam<ViewCase> {};

TEST_P(Viewer, LoadsInChromiumWithoutErrorDrawsTheObjectAndEmbedsTheResult) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  const fs::path dir = scratch_directory("viewer");
  std::vector<std::string> args = {"run", std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/" + GetParam().experiment + ".ini",
                                   "--out", dir.string()};
  args.insert(args.end(), GetParam().overrides.begin(), GetParam().overrides.end());
  const CommandResult run = run_command(args);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const fs::path page = dir / "view.html";
  ASSERT_TRUE(fs::exists(page)) << run.out;
  const json result = json::parse(read_file(dir / "result.json"));

  // The embedded data is the result.json, byte for byte once the script escape is undone.
  std::string embedded = between(read_file(page), "<script type=\"application/json\" id=\"result\">", "</script>");
  for (std::size_t k = embedded.find("<\\/"); k != std::string::npos; k = embedded.find("<\\/", k)) embedded.erase(k + 1, 1);
  EXPECT_EQ(embedded, read_file(dir / "result.json"));
  EXPECT_EQ(read_file(page).find("src=\"http"), std::string::npos) << "the page fetches something";

  // Run by the browser: no error, and what it drew is the result's.
  const std::string dom = chromium({"--dump-dom"}, page);
  EXPECT_NE(dom.find("data-status=\"drawn\""), std::string::npos) << between(dom, "<body", ">");
  EXPECT_EQ(between(dom, "<ul id=\"errors\">", "</ul>"), "");
  const json digest = json::parse(between(dom, "<pre id=\"digest\">", "</pre>"));
  EXPECT_EQ(digest["status"], result["status"]);
  EXPECT_EQ(digest["points"], result["object"]["points"].size());
  EXPECT_EQ(digest["faces"], result["object"]["faces"].size());
  EXPECT_EQ(digest["contacts"], result["grasp"]["contacts"]);
  const json& icrs = result["search"]["icrs"];
  const json last = icrs.empty() ? json::array() : icrs.back()["regions"];
  ASSERT_EQ(digest["regions"].size(), last.size());
  for (std::size_t i = 0; i < last.size(); ++i) EXPECT_EQ(digest["regions"][i], last[i]["members"]);
  EXPECT_EQ(digest["bodies"], result["grasp"]["hand"].value("bodies", json::array()).size());
  EXPECT_EQ(digest["plane"], result.contains("environment"));

  // The screenshot is not blank: a fifth of its pixels or more are not the white background
  // (the object, the hand); where there are regions, the first finger's red among them.
  chromium({"--screenshot=" + (dir / "shot.png").string()}, page);
  int channels = 0;
  const auto rows = png_pixels(read_file(dir / "shot.png"), channels);
  ASSERT_EQ(rows.size(), 600u);
  std::size_t drawn = 0, coloured = 0, total = 0;
  for (const auto& row : rows)
    for (std::size_t x = 0; x + channels <= row.size(); x += channels, ++total) {
      const int r = row[x], g = row[x + 1], b = row[x + 2];
      if (r < 250 || g < 250 || b < 250) ++drawn;
      if (r > g + 60 && r > b + 60) ++coloured;  // the first finger's red
    }
  EXPECT_GT(drawn, total / 5) << "the screenshot is blank";
  if (!icrs.empty()) EXPECT_GT(coloured, 50u) << "no region in the first finger's colour";
  fs::remove_all(dir);
}

// `reachgrasp hand --out`'s page: the hand alone, at rest, each fingertip's normal an
// arrow, and a slider through its starting postures; not blank.
TEST(HandViewer, LoadsInChromiumWithoutErrorAndDrawsTheHandItsNormalsAndItsPostures) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  const fs::path dir = scratch_directory("hand_viewer");
  const CommandResult run =
      run_command({"hand", std::string(REACHGRASP_SOURCE_DIR) + "/hands/gripper/hand.ini", "--out", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const json report = json::parse(read_file(dir / "hand.json"));
  const fs::path page = dir / "hand.html";
  const std::string dom = chromium({"--dump-dom"}, page);
  EXPECT_NE(dom.find("data-status=\"drawn\""), std::string::npos) << between(dom, "<body", ">");
  EXPECT_EQ(between(dom, "<ul id=\"errors\">", "</ul>"), "");
  EXPECT_NE(dom.find("id=\"posture\""), std::string::npos) << "no posture slider";
  const json digest = json::parse(between(dom, "<pre id=\"digest\">", "</pre>"));
  EXPECT_EQ(digest["status"], "hand");
  EXPECT_EQ(digest["bodies"], report["rest"]["hand"]["bodies"].size());
  EXPECT_EQ(digest["normals"], report["fingers"].size());
  EXPECT_EQ(digest["postures"], report["postures"].size());
  chromium({"--screenshot=" + (dir / "shot.png").string()}, page);
  int channels = 0;
  const auto rows = png_pixels(read_file(dir / "shot.png"), channels);
  ASSERT_EQ(rows.size(), 600u);
  std::size_t drawn = 0, total = 0;
  for (const auto& row : rows)
    for (std::size_t x = 0; x + channels <= row.size(); x += channels, ++total)
      if (row[x] < 250 || row[x + 1] < 250 || row[x + 2] < 250) ++drawn;
  EXPECT_GT(drawn, total / 10) << "the screenshot is blank";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Spatial, Viewer,
    ::testing::Values(ViewCase{"sphere_free_fingertips", {}},
                      ViewCase{"sphere_sah", {"--set", "search.start=189,489,812,867"}},
                      ViewCase{"sphere_barrett", {}},
                      ViewCase{"sphere_free_fingertips", {"--set", "environment.plane=z"}}));

}  // namespace
}  // namespace reachgrasp::testing
