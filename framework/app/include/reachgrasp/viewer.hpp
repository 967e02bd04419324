#pragma once
// The 3-D view of a result (issue 14): one self-contained HTML page, three.js inlined, that
// draws a 3-D object's result.json in WebGL. Nothing is fetched when it is opened.

#include <filesystem>
#include <optional>
#include <string>

namespace reachgrasp {

// Where three.js is read from to be inlined: $REACHGRASP_THREE_JS, else Debian's
// libjs-three (/usr/share/javascript/three), its three.min.js and OrbitControls.js; nullopt
// (and why, in *why) when they are not there.
struct ThreeJs {
  std::string library, controls;
};
std::optional<ThreeJs> find_three_js(std::string* why = nullptr);

// The page: `result_json` (a result.json document) embedded as a JSON script element
// (id "result"), three.js and its orbit controls inlined, and a viewer that draws the
// object's mesh (object.points, object.faces) with the last ICRS's regions coloured per
// finger, the final contacts with their friction cones (contact.cone_edges edges along
// object.tangents' frames, drawn outside the object), the fingertips and the hand's
// collision bodies. Drag to turn, scroll to zoom. Once drawn it sets
// document.body.dataset.status to "drawn" (or "error"), lists any error or console.error in
// the element #errors, and writes in #digest what it drew, as JSON: status, points, faces,
// contacts, regions (members per finger), bodies (how many), normals (fingertip normals
// drawn), postures.
//
// Given the hand.json of `reachgrasp hand` (hand_report) instead, it draws the hand alone
// at rest, each fingertip's outward normal an arrow, with a slider through its starting
// postures; status "hand".
std::string render_viewer_html(const std::string& result_json, const ThreeJs& three, const std::string& title);

}  // namespace reachgrasp
