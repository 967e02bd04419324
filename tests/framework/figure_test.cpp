#include "reachgrasp/figure.hpp"

#include <cmath>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reachgrasp/object.hpp"
#include "reachgrasp/search.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr std::size_t kN = 36;

// A 12 x 6 rectangle, centred, 36 points one unit apart, counter-clockwise from the
// bottom edge: 0..11 bottom (y = -3), 12..17 right, 18..29 top (y = 3), 30..35 left.
Object rectangle() {
  std::vector<Vector2d> points, normals;
  for (int k = 0; k < 12; ++k) points.emplace_back(-5.5 + k, -3.0), normals.emplace_back(0.0, 1.0);
  for (int k = 0; k < 6; ++k) points.emplace_back(6.0, -2.5 + k), normals.emplace_back(-1.0, 0.0);
  for (int k = 0; k < 12; ++k) points.emplace_back(5.5 - k, 3.0), normals.emplace_back(0.0, -1.0);
  for (int k = 0; k < 6; ++k) points.emplace_back(-6.0, 2.5 - k), normals.emplace_back(1.0, 0.0);
  return Object(std::move(points), std::move(normals), "rectangle 12 x 6, 36 points");
}

IcrsRecord record(const Grasp& seed, std::vector<CircularInterval> regions) {
  IcrsRecord r;
  r.regions.status = FcStatus::force_closure;
  r.regions.seed = seed;
  r.regions.box = RegionSet(std::vector<ContactRegion>(regions.begin(), regions.end()));
  return r;
}

// Found: grasp (5, 24), (-0.5, -3) and (-0.5, 3), face to face; two ICRS, the second
// wrapping past N-1 on finger 0; a hand reaching outside the object's bounding box.
SearchResult two_finger_result() {
  SearchResult result;
  result.status = SearchStatus::found;
  result.has_grasp = true;
  result.grasp = Grasp{5, 24};
  result.quality.status = FcStatus::force_closure;
  result.quality.epsilon = 0.1234;
  result.ik.cost = 0.0;
  result.starts = {Grasp{8, 21}};
  result.icrs.push_back(record(Grasp{8, 21}, {CircularInterval::from_bounds(3, 10, kN),
                                              CircularInterval::from_bounds(19, 26, kN)}));
  result.icrs.push_back(record(Grasp{0, 17}, {CircularInterval::from_bounds(33, 2, kN),
                                              CircularInterval::from_bounds(14, 20, kN)}));
  result.iterations = 2;
  result.evaluations = 17;
  result.hand.fingertips = {Vector3d(-0.5, -3, 0), Vector3d(-0.5, 3, 0)};
  result.hand.links = {{Vector3d(-0.5, -3, 0), Vector3d(0, -9, 1)},
                       {Vector3d(-0.5, 3, 0), Vector3d(-0.5, 5, 0), Vector3d(7, 5, 0), Vector3d(7, -9, 0),
                        Vector3d(0, -9, 1)}};
  return result;
}

FigureOptions two_finger_options() {
  FigureOptions options;
  options.friction = 0.5;
  options.finger_names = {"left", "right"};
  options.title = "rectangle.ini: found";
  return options;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The start tags of the elements of a class (exact class value).
std::vector<std::string> elements(const std::string& svg, const std::string& cls) {
  const std::regex tag("<[a-z]+ [^>]*class=\"" + cls + "\"[^>]*>");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it)
    out.push_back(it->str());
  return out;
}

std::string attribute(const std::string& tag, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(tag, m, std::regex(" " + name + "=\"([^\"]*)\""))) return "";
  return m[1];
}

double number(const std::string& tag, const std::string& name) {
  const std::string text = attribute(tag, name);
  EXPECT_FALSE(text.empty()) << name << " missing in " << tag;
  return text.empty() ? NAN : std::stod(text);
}

// The contents of the texts of a class.
std::vector<std::string> texts(const std::string& svg, const std::string& cls) {
  const std::regex tag("<text [^>]*class=\"" + cls + "\"[^>]*>([^<]*)</text>");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// The <g class="cls"> element, up to its matching </g>; empty when there is none.
std::string group(const std::string& svg, const std::string& cls) {
  const std::size_t begin = svg.find("<g class=\"" + cls + "\"");
  if (begin == std::string::npos) return "";
  int depth = 0;
  for (std::size_t at = begin; at < svg.size(); ++at) {
    if (svg.compare(at, 3, "<g ") == 0 || svg.compare(at, 3, "<g>") == 0) ++depth;
    if (svg.compare(at, 4, "</g>") == 0 && --depth == 0) return svg.substr(begin, at + 4 - begin);
  }
  ADD_FAILURE() << "unclosed group " << cls;
  return "";
}

// Every drawn position (circle centres, line ends, polyline/polygon points) of a fragment.
std::vector<Vector2d> positions(const std::string& svg) {
  std::vector<Vector2d> out;
  const std::regex circle("cx=\"([^\"]*)\" cy=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  const std::regex line("x1=\"([^\"]*)\" y1=\"([^\"]*)\" x2=\"([^\"]*)\" y2=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator(); ++it) {
    out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    out.emplace_back(std::stod((*it)[3]), std::stod((*it)[4]));
  }
  const std::regex points(" points=\"([^\"]*)\"");
  const std::regex pair("(-?[0-9.]+),(-?[0-9.]+)");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), points); it != std::sregex_iterator(); ++it) {
    const std::string list = (*it)[1];
    for (auto p = std::sregex_iterator(list.begin(), list.end(), pair); p != std::sregex_iterator(); ++p)
      out.emplace_back(std::stod((*p)[1]), std::stod((*p)[2]));
  }
  return out;
}

Vector2d centre(const std::string& tag) { return {number(tag, "cx"), number(tag, "cy")}; }

TEST(FigureSvg, IsOneBalancedSvgDocument) {
  const std::string svg = render_figure_svg(rectangle(), two_finger_result(), two_finger_options());
  ASSERT_EQ(svg.rfind("<svg", 0), 0u);
  ASSERT_GE(svg.size(), 7u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_GT(count(svg, "<g "), 5u);
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<text "), count(svg, "</text>"));
  EXPECT_EQ(count(svg, "<"), count(svg, ">"));
}

TEST(FigureSvg, FitsTheObjectAndTheHandInsideTheObjectPanel) {
  const std::string svg = render_figure_svg(rectangle(), two_finger_result(), two_finger_options());
  const std::string panel = group(svg, "panel-object");
  ASSERT_FALSE(panel.empty());
  const std::vector<std::string> frame = elements(panel, "frame");
  ASSERT_EQ(frame.size(), 1u);
  const double x = number(frame[0], "x"), y = number(frame[0], "y");
  const double w = number(frame[0], "width"), h = number(frame[0], "height");
  const std::vector<Vector2d> drawn = positions(panel);
  ASSERT_GT(drawn.size(), kN);
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  for (const Vector2d& p : drawn) {
    EXPECT_GE(p.x(), x);
    EXPECT_LE(p.x(), x + w);
    EXPECT_GE(p.y(), y);
    EXPECT_LE(p.y(), y + h);
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
  }
  // The hand spans y in [-9, 5] (14 units), the widest extent: it fills the panel height.
  EXPECT_GT(max_y - min_y, 0.85 * h);

  // Equal scale on both axes: the 12 x 6 rectangle's corners-to-be (points 0 and 11 on
  // the bottom edge, 11 apart; points 12 and 17 on the right edge, 5 apart).
  const std::vector<std::string> dots = elements(panel, "point");
  ASSERT_EQ(dots.size(), kN);
  const double horizontal = centre(dots[11]).x() - centre(dots[0]).x();
  const double vertical = centre(dots[12]).y() - centre(dots[17]).y();  // y up: 17 is above 12
  EXPECT_GT(vertical, 0);
  EXPECT_NEAR(horizontal / 11.0, vertical / 5.0, 0.01);
}

TEST(FigureSvg, NumbersEveryBoxInGraspSpaceAndSplitsTheWrappedOne) {
  const std::string svg = render_figure_svg(rectangle(), two_finger_result(), two_finger_options());
  const std::string panel = group(svg, "panel-grasp-space");
  ASSERT_FALSE(panel.empty());
  const std::vector<std::string> boxes = elements(panel, "box");
  std::map<std::string, std::vector<std::string>> by_number;
  for (const std::string& box : boxes) by_number[attribute(box, "data-box")].push_back(box);
  ASSERT_EQ(by_number.size(), 2u);
  EXPECT_EQ(by_number["1"].size(), 1u);
  ASSERT_EQ(by_number["2"].size(), 2u);  // u1 in 33..35 and 0..2
  EXPECT_EQ(texts(panel, "box-label"), (std::vector<std::string>{"1", "2", "2"}));
  EXPECT_TRUE(texts(svg, "box-label").size() == 3u) << "box numbers only in grasp space";

  // The two pieces of box 2 touch the left and the right side of grasp space, 3 cells each.
  const std::string frame = elements(panel, "frame").at(0);
  const double left = number(frame, "x"), side = number(frame, "width");
  const double cell = side / kN;
  const std::string& first = by_number["2"][0];
  const std::string& second = by_number["2"][1];
  EXPECT_NEAR(number(first, "x"), left + 33 * cell, 0.01);
  EXPECT_NEAR(number(first, "width"), 3 * cell, 0.01);
  EXPECT_NEAR(number(second, "x"), left, 0.01);
  EXPECT_NEAR(number(second, "width"), 3 * cell, 0.01);
  // Both span u2 in 14..20: 7 cells, the same rows.
  EXPECT_NEAR(number(first, "height"), 7 * cell, 0.01);
  EXPECT_EQ(attribute(first, "y"), attribute(second, "y"));
}

TEST(FigureSvg, ABoxWrappingOnBothAxesIsFourRectanglesWithOneNumber) {
  SearchResult result = two_finger_result();
  result.icrs.push_back(record(Grasp{35, 0}, {CircularInterval::from_bounds(34, 1, kN),
                                              CircularInterval::from_bounds(30, 3, kN)}));
  const std::string panel = group(render_figure_svg(rectangle(), result, two_finger_options()), "panel-grasp-space");
  std::size_t third = 0;
  for (const std::string& box : elements(panel, "box")) third += attribute(box, "data-box") == "3";
  EXPECT_EQ(third, 4u);
  EXPECT_EQ(texts(panel, "box-label"), (std::vector<std::string>{"1", "2", "2", "3", "3", "3", "3"}));
}

TEST(FigureSvg, GraspSpaceHasItsOriginBottomLeft) {
  const std::string panel =
      group(render_figure_svg(rectangle(), two_finger_result(), two_finger_options()), "panel-grasp-space");
  const std::string frame = elements(panel, "frame").at(0);
  const double left = number(frame, "x"), top = number(frame, "y"), side = number(frame, "width");
  const double cell = side / kN;
  const std::vector<std::string> final_grasp = elements(panel, "final-grasp");
  ASSERT_EQ(final_grasp.size(), 1u);
  EXPECT_NEAR(number(final_grasp[0], "cx"), left + 5.5 * cell, 0.01);          // u1 = 5
  EXPECT_NEAR(number(final_grasp[0], "cy"), top + side - 24.5 * cell, 0.01);   // u2 = 24, up
  const std::vector<std::string> start = elements(panel, "start");
  ASSERT_EQ(start.size(), 1u);
  EXPECT_EQ(attribute(start[0], "fill"), "none");
  EXPECT_NEAR(number(start[0], "cx"), left + 8.5 * cell, 0.01);
  EXPECT_NEAR(number(start[0], "cy"), top + side - 21.5 * cell, 0.01);
  // Ticks at 0, N/4, N/2, 3N/4, N on both axes.
  EXPECT_EQ(texts(panel, "tick-label"),
            (std::vector<std::string>{"0", "0", "9", "9", "18", "18", "27", "27", "36", "36"}));
  EXPECT_EQ(texts(panel, "axis-label"),
            (std::vector<std::string>{"u1: contact of left", "u2: contact of right"}));
}

TEST(FigureSvg, DrawsTheFinalContactsInTheirFingerColoursWithYUp) {
  const std::string svg = render_figure_svg(rectangle(), two_finger_result(), two_finger_options());
  const std::vector<std::string> contacts = elements(svg, "contact");
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(attribute(contacts[0], "fill"), "#d62728");
  EXPECT_EQ(attribute(contacts[1], "fill"), "#1f77b4");
  // Contact 5 is (-0.5, -3), contact 24 is (-0.5, 3): same column, finger 0 below.
  EXPECT_NEAR(number(contacts[0], "cx"), number(contacts[1], "cx"), 0.01);
  EXPECT_GT(number(contacts[0], "cy"), number(contacts[1], "cy"));
  // First start: hollow, labelled #1; fingertips: one cross each; the hand's two links.
  const std::string object_panel = group(svg, "panel-object");
  const std::vector<std::string> start = elements(object_panel, "start");
  ASSERT_EQ(start.size(), 2u);
  EXPECT_EQ(attribute(start[0], "fill"), "none");
  EXPECT_EQ(attribute(start[1], "stroke"), "#1f77b4");
  EXPECT_EQ(texts(object_panel, "start-label"), (std::vector<std::string>{"#1", "#1"}));
  EXPECT_EQ(elements(svg, "fingertip").size(), 2u);
  EXPECT_EQ(elements(svg, "link").size(), 2u);
}

TEST(FigureSvg, DrawsOneFrictionConePerContactInsideTheObject) {
  for (double mu : {0.5, 0.2}) {
    FigureOptions options = two_finger_options();
    options.friction = mu;
    const std::string svg = render_figure_svg(rectangle(), two_finger_result(), options);
    EXPECT_EQ(count(svg, "class=\"cone\""), 2u);
    const std::vector<std::string> contacts = elements(svg, "contact");
    ASSERT_EQ(contacts.size(), 2u);
    const double separation = number(contacts[0], "cy") - number(contacts[1], "cy");  // 6 units
    const std::vector<std::string> edges = elements(svg, "cone-edge");
    ASSERT_EQ(edges.size(), 4u);
    for (std::size_t e = 0; e < 4; ++e) {
      const std::size_t finger = e / 2;
      const Vector2d from(number(edges[e], "x1"), number(edges[e], "y1"));
      const Vector2d to(number(edges[e], "x2"), number(edges[e], "y2"));
      EXPECT_NEAR((from - centre(contacts[finger])).norm(), 0.0, 0.01);
      const Vector2d d = to - from;
      // Inside: finger 0 is on the bottom edge, its cone points up (smaller y); finger 1 down.
      if (finger == 0) EXPECT_LT(d.y(), 0) << e;
      else EXPECT_GT(d.y(), 0) << e;
      EXPECT_NEAR(std::abs(d.x() / d.y()), mu, 0.01) << e;   // half-angle atan(μ)
      EXPECT_NEAR(d.norm() / separation, 0.12 * 12 / 6, 0.01) << e;  // 12% of the object size
    }
    // The two edges of a cone open to both sides of the normal.
    EXPECT_LT((number(edges[0], "x2") - number(edges[0], "x1")) * (number(edges[1], "x2") - number(edges[1], "x1")),
              0);
  }
}

TEST(FigureSvg, DrawsEachIcrAlongTheContourWalkingForward) {
  const std::string panel = group(render_figure_svg(rectangle(), two_finger_result(), two_finger_options()),
                                  "panel-object");
  const std::vector<std::string> icrs = elements(panel, "icr");
  ASSERT_EQ(icrs.size(), 4u);
  EXPECT_EQ(attribute(icrs[0], "stroke"), "#d62728");
  EXPECT_EQ(attribute(icrs[1], "stroke"), "#1f77b4");
  EXPECT_EQ(attribute(icrs[2], "data-icrs"), "2");
  // ICRS 2, finger 0: 33, 34, 35, 0, 1, 2 plus a half-step at each end.
  const std::vector<Vector2d> path = positions(icrs[2]);
  ASSERT_EQ(path.size(), 8u);
  const std::vector<std::string> dots = elements(panel, "point");
  const std::vector<std::size_t> walk = {33, 34, 35, 0, 1, 2};
  for (std::size_t i = 0; i < walk.size(); ++i)
    EXPECT_NEAR((path[i + 1] - centre(dots[walk[i]])).norm(), 0.0, 0.02) << i;
  EXPECT_NEAR((path[0] - 0.5 * (centre(dots[32]) + centre(dots[33]))).norm(), 0.0, 0.02);
  EXPECT_NEAR((path[7] - 0.5 * (centre(dots[2]) + centre(dots[3]))).norm(), 0.0, 0.02);
}

TEST(FigureSvg, CaptionGivesStatusContactsCostQualityAndIcrsCount) {
  const std::string svg = render_figure_svg(rectangle(), two_finger_result(), two_finger_options());
  const std::string caption = group(svg, "caption");
  ASSERT_FALSE(caption.empty());
  EXPECT_NE(caption.find("status: found"), std::string::npos) << caption;
  EXPECT_NE(caption.find("contacts: (5, 24)"), std::string::npos) << caption;
  EXPECT_NE(caption.find("R = 0,"), std::string::npos) << caption;
  EXPECT_NE(caption.find("ε = 0.1234"), std::string::npos) << caption;
  EXPECT_NE(caption.find("ICRS: 2"), std::string::npos) << caption;
  const std::string legend = group(svg, "legend");
  EXPECT_NE(legend.find(">left<"), std::string::npos);
  EXPECT_NE(legend.find(">right<"), std::string::npos);
  EXPECT_EQ(elements(legend, "swatch").size(), 2u);
}

TEST(FigureSvg, WithoutAGraspHasNoContactsNorCones) {
  SearchResult result = two_finger_result();
  result.status = SearchStatus::exhausted;
  result.has_grasp = false;
  result.hand = HandConfiguration{};
  const std::string svg = render_figure_svg(rectangle(), result, two_finger_options());
  EXPECT_EQ(count(svg, "class=\"cone\""), 0u);
  EXPECT_TRUE(elements(svg, "contact").empty());
  EXPECT_TRUE(elements(svg, "final-grasp").empty());
  EXPECT_FALSE(group(svg, "panel-grasp-space").empty());  // two fingers, from the start
  const std::string caption = group(svg, "caption");
  EXPECT_NE(caption.find("status: exhausted"), std::string::npos) << caption;
  EXPECT_NE(caption.find("contacts: none"), std::string::npos) << caption;
}

TEST(FigureSvg, ThreeFingersHaveNoGraspSpacePanel) {
  SearchResult result = two_finger_result();
  result.grasp = Grasp{5, 15, 24};
  result.starts = {Grasp{8, 15, 21}};
  result.icrs = {record(Grasp{8, 15, 21}, {CircularInterval::from_bounds(3, 10, kN),
                                          CircularInterval::from_bounds(14, 16, kN),
                                          CircularInterval::from_bounds(19, 26, kN)})};
  result.hand.fingertips.emplace_back(6, 0, 0);
  FigureOptions options = two_finger_options();
  options.finger_names.push_back("thumb");
  const std::string svg = render_figure_svg(rectangle(), result, options);
  EXPECT_EQ(svg.find("panel-grasp-space"), std::string::npos);
  EXPECT_TRUE(elements(svg, "box").empty());
  EXPECT_EQ(count(svg, "class=\"cone\""), 3u);
  const std::vector<std::string> contacts = elements(svg, "contact");
  ASSERT_EQ(contacts.size(), 3u);
  EXPECT_EQ(attribute(contacts[2], "fill"), "#2ca02c");
  EXPECT_EQ(elements(svg, "icr").size(), 3u);
  // One panel: narrower than the two-panel figure.
  const std::string two = render_figure_svg(rectangle(), two_finger_result(), two_finger_options());
  EXPECT_LT(std::stod(attribute(svg.substr(0, svg.find('>') + 1), "width")),
            std::stod(attribute(two.substr(0, two.find('>') + 1), "width")));
}

TEST(FigureSvg, IsDeterministic) {
  const Object object = rectangle();
  const SearchResult result = two_finger_result();
  const FigureOptions options = two_finger_options();
  const std::string first = render_figure_svg(object, result, options);
  EXPECT_EQ(first, render_figure_svg(object, result, options));
  EXPECT_EQ(first, render_figure_svg(rectangle(), two_finger_result(), two_finger_options()));
}

TEST(FigureSvg, EscapesText) {
  FigureOptions options = two_finger_options();
  options.title = "a<&>b \"q\"";
  options.finger_names = {"<thumb>", "R&D"};
  SearchResult result = two_finger_result();
  result.message = "x < y";
  const std::string svg = render_figure_svg(rectangle(), result, options);
  EXPECT_NE(svg.find("a&lt;&amp;&gt;b &quot;q&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("<&>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;thumb&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("<thumb>"), std::string::npos);
  EXPECT_NE(svg.find("R&amp;D"), std::string::npos);
  EXPECT_NE(svg.find("x &lt; y"), std::string::npos);
  EXPECT_EQ(count(svg, "<"), count(svg, ">"));
}

TEST(FigureSvg, RejectsAResultThatDoesNotFitTheObject) {
  SearchResult result = two_finger_result();
  result.grasp = Grasp{5, kN};
  EXPECT_THROW(render_figure_svg(rectangle(), result, two_finger_options()), std::invalid_argument);
  result = two_finger_result();
  result.icrs.push_back(record(Grasp{0, 1}, {CircularInterval(0, 2, 40), CircularInterval(1, 2, 40)}));
  EXPECT_THROW(render_figure_svg(rectangle(), result, two_finger_options()), std::invalid_argument);
}

// Collision bodies drawn projected on the plane: a capsule as a round-capped stroke of its
// diameter, a sphere as a circle of its radius, a box by its 12 edges; the bodies of a
// finger that fails a check, and a palm meeting the object, in red with class
// "violation"; the caption names the failed checks and the prism's thickness.
TEST(FigureSvg, DrawsCollisionBodiesAndMarksViolations) {
  SearchResult result = two_finger_result();
  result.hand.bodies = {{"left_tip", BodyShape::sphere, 0, true, 0.5, {}},
                        {"right_link", BodyShape::capsule, 1, false, 0.25, {}},
                        {"right_tip", BodyShape::sphere, 1, true, 0.5, {}},
                        {"palm", BodyShape::box, -1, false, 0.0, Vector3d(1, 2, 3)}};
  result.hand.body_poses.resize(4);
  result.hand.body_poses[0].a = result.hand.body_poses[0].b = Vector3d(-0.5, -3.5, 0);
  result.hand.body_poses[1].a = Vector3d(-0.5, 4, 0);
  result.hand.body_poses[1].b = Vector3d(-0.5, 8, 0);
  result.hand.body_poses[2].a = result.hand.body_poses[2].b = Vector3d(-0.5, 3.5, 0);
  result.hand.body_poses[3].a = Vector3d(0, -9, 1);
  result.ik.reach.finger_count = 2;
  result.ik.reach.fingers[1].failed = true;
  result.ik.reach.distance = CheckStatus::pass;
  result.ik.reach.hand_self = CheckStatus::fail;
  result.ik.reach.palm_clearance = 2.0;
  FigureOptions options = two_finger_options();
  options.thickness = 20;
  std::string svg = render_figure_svg(rectangle(), result, options);
  const auto fine = elements(svg, "body");
  const auto marked = elements(svg, "body violation");
  ASSERT_EQ(fine.size(), 2u);    // the left tip and the palm
  ASSERT_EQ(marked.size(), 2u);  // the right finger's link and tip
  EXPECT_EQ(attribute(fine[0], "data-body"), "left_tip");
  EXPECT_EQ(attribute(fine[1], "data-body"), "palm");
  EXPECT_EQ(attribute(marked[0], "data-body"), "right_link");
  EXPECT_EQ(attribute(marked[0], "stroke"), "#d62728");
  EXPECT_EQ(count(group(svg, "bodies"), "class=\"box-edge\""), 12u);
  // Sizes in pixels, at the panel's scale: a capsule's stroke is its diameter, a
  // sphere's circle its radius.
  const double scale = number(marked[1], "r") / 0.5;
  EXPECT_NEAR(number(marked[0], "stroke-width"), 2 * 0.25 * scale, 1e-6);
  EXPECT_NEAR(number(fine[0], "r"), 0.5 * scale, 1e-6);
  EXPECT_NE(svg.find("reachability checks failed: hand_self"), std::string::npos);
  EXPECT_NE(svg.find("solid: a prism 20 thick"), std::string::npos);
  // The palm meeting the object is marked too.
  result.ik.reach.palm_clearance = -1.0;
  svg = render_figure_svg(rectangle(), result, options);
  EXPECT_EQ(elements(svg, "body violation").size(), 3u);
}

}  // namespace
}  // namespace reachgrasp
