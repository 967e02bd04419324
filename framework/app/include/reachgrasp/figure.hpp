#pragma once
// The figure of a search result (the paper's Figs. 4-6), as an SVG document.

#include <string>
#include <vector>

namespace reachgrasp {

class GraspProblem;
class Object;
struct SearchResult;

struct FigureOptions {
  double friction = 0.5;                  // μ, to draw friction cones at the final contacts
  std::vector<std::string> finger_names;  // legend, one per finger ("finger i" when missing)
  std::string title;                      // e.g. experiment file name and status
  double thickness = 0.0;                 // the object's prism thickness, for the caption (0: none)
};

// An SVG document (UTF-8 text, ending in "</svg>\n") showing a search result:
//
// Left panel, the object plane (equal scale on both axes, y up, fitted to the object
// and to the hand, which may lie outside it): the discretised contour and its points;
// each ICR of every ICRS as a thick semi-transparent stroke in its finger's colour,
// from lo to hi walked forward (extended half a sample spacing past each end so a
// one-point region shows); the first start's contacts (hollow circles, "#1"); the
// final contacts (result.grasp, when has_grasp) as filled circles with their friction
// cones (edges n ± μt inside the object, ~12% of the object size); the hand's link
// polylines and fingertips (crosses), projected on the plane; the hand's collision
// bodies projected on the plane (capsules as round-capped strokes of their diameter,
// spheres as circles, boxes by their edges), red with class "violation" where a finger
// fails a check of the criterion, or the palm meets the object; a legend and a caption
// (status, contacts, R, ε, failed checks, the prism's thickness, number of ICRS).
//
// Right panel, only for two-finger results: grasp space [0,N)×[0,N) (u1 = finger 0
// horizontal, u2 = finger 1 vertical, origin bottom-left, one cell per grasp); each
// ICRS box a rectangle numbered 1..k in generation order (a box wrapping past N-1 is
// 2 or 4 rectangles with the same number); the first start a hollow circle, the final
// grasp a filled dot; ticks at 0, N/4, N/2, 3N/4, N.
//
// Elements carry classes for tools and tests: panel-object, panel-grasp-space, icr,
// start, contact, cone, link, fingertip, body, violation, box, box-label, final-grasp,
// legend, caption.
// Deterministic: the same input gives the same bytes. Throws std::invalid_argument when
// the result does not fit the object (a contact or an interval outside 0..N-1).
std::string render_figure_svg(const Object& object, const SearchResult& result,
                              const FigureOptions& options);

// The figure of any problem's result: a planar one's as above (the caption with its prism's
// thickness); a 3-D one's in one panel, the object in orthographic projection (seen from
// azimuth 35°, elevation 25°): the faces of its mesh that face the viewer, far first,
// shaded by their slant (class face); the regions of the last ICRS as dots on the points
// that face the viewer (icr, member); the final contacts (contact) with the 8 edges of
// their friction cones drawn outside the object (cone-edge); the hand's links and
// fingertips; the legend and the caption.
std::string render_figure_svg(const GraspProblem& problem, const SearchResult& result, FigureOptions options);

}  // namespace reachgrasp
