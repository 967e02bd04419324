#include "reachgrasp/viewer.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Text inside a <script> element must not close it.
std::string in_script(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '<' && k + 1 < text.size() && text[k + 1] == '/') {
      out += "<\\/";
      ++k;
    } else {
      out += text[k];
    }
  }
  return out;
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

constexpr const char* kViewer = R"JS(
(function () {
  const errors = document.getElementById('errors');
  const fail = (text) => {
    const item = document.createElement('li');
    item.textContent = String(text);
    errors.appendChild(item);
    document.body.dataset.status = 'error';
  };
  window.addEventListener('error', (e) => fail(e.message));
  const consoleError = console.error.bind(console);
  console.error = (...args) => { fail(args.join(' ')); consoleError(...args); };
  try {
    const data = JSON.parse(document.getElementById('result').textContent);
    const object = data.object;
    const colours = [0xd62728, 0x1f77b4, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x8c564b, 0xe377c2, 0x17becf];
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xffffff);
    const vector = (p) => new THREE.Vector3(p[0], p[1], p[2]);

    // The object (a hand's page has none): its mesh, each vertex grey or its finger's
    // colour in the last ICRS.
    const n = object ? object.points.length : 0;
    const icrs = data.search ? data.search.icrs : [];
    const regions = icrs.length ? icrs[icrs.length - 1].regions.map((r) => r.members || []) : [];
    let geometry = null;
    if (object) {
      const positions = new Float32Array(3 * n), shades = new Float32Array(3 * n).fill(0.75);
      object.points.forEach((p, k) => positions.set(p, 3 * k));
      regions.forEach((members, finger) => {
        const c = new THREE.Color(colours[finger % colours.length]);
        members.forEach((k) => shades.set([c.r, c.g, c.b], 3 * k));
      });
      geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
      geometry.setAttribute('color', new THREE.BufferAttribute(shades, 3));
      geometry.setIndex([].concat(...object.faces));
      geometry.computeVertexNormals();
      geometry.computeBoundingSphere();
      scene.add(new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({vertexColors: THREE.VertexColors})));
    }

    // The hand: its fingertips, their outward normals where given, and its collision bodies.
    const handMaterial = new THREE.MeshLambertMaterial({color: 0x777777, transparent: true, opacity: 0.55});
    let drawnBodies = 0, drawnNormals = 0;
    const drawHand = (hand, size) => {
      const group = new THREE.Group();
      drawnBodies = 0;
      drawnNormals = 0;
      (hand.fingertips || []).forEach((tip, finger) => {
        const dot = new THREE.Mesh(new THREE.SphereGeometry(0.015 * size, 8, 6), new THREE.MeshBasicMaterial({color: 0x000000}));
        dot.position.copy(vector(tip));
        group.add(dot);
        if (hand.fingertip_normals) {
          group.add(new THREE.ArrowHelper(vector(hand.fingertip_normals[finger]), vector(tip), 0.35 * size,
                                          colours[finger % colours.length]));
          ++drawnNormals;
        }
      });
      (hand.bodies || []).forEach((body) => {
        ++drawnBodies;
        const a = vector(body.a);
        if (body.shape === 'sphere' || body.shape === 'capsule') {
          const ends = body.shape === 'capsule' ? [a, vector(body.b)] : [a];
          ends.forEach((e) => {
            const s = new THREE.Mesh(new THREE.SphereGeometry(body.radius, 12, 8), handMaterial);
            s.position.copy(e);
            group.add(s);
          });
          if (ends.length === 2) {
            const axis = ends[1].clone().sub(ends[0]);
            const tube = new THREE.Mesh(new THREE.CylinderGeometry(body.radius, body.radius, axis.length(), 12), handMaterial);
            tube.position.copy(ends[0].clone().add(ends[1]).multiplyScalar(0.5));
            tube.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.clone().normalize());
            group.add(tube);
          }
          return;
        }
        const r = body.rotation;
        const frame = new THREE.Matrix4().set(r[0][0], r[0][1], r[0][2], a.x, r[1][0], r[1][1], r[1][2], a.y,
                                              r[2][0], r[2][1], r[2][2], a.z, 0, 0, 0, 1);
        if (body.shape === 'box') {
          const h = body.half_extents;
          const box = new THREE.Mesh(new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]), handMaterial);
          frame.decompose(box.position, box.quaternion, box.scale);
          group.add(box);
        } else if (body.shape === 'convex') {
          const points = [];
          body.edges.forEach(([i, j]) => points.push(vector(body.vertices[i]), vector(body.vertices[j])));
          const lines = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points), new THREE.LineBasicMaterial({color: 0x555555}));
          frame.decompose(lines.position, lines.quaternion, lines.scale);
          group.add(lines);
        }
      });
      return group;
    };
    // A result's grasp, or a hand's page (hand.json): the hand at rest.
    const grasp = data.grasp || (data.rest ? {hand: data.rest.hand} : null);
    let handGroup = drawHand(grasp && grasp.hand ? grasp.hand : {}, geometry ? geometry.boundingSphere.radius : 1);
    // Without an object, the scene's scale is the hand's: drawn again at its own size.
    const sphere = geometry ? geometry.boundingSphere : new THREE.Box3().setFromObject(handGroup).getBoundingSphere(new THREE.Sphere());
    const size = Math.max(sphere.radius, 1e-9);
    if (!geometry) handGroup = drawHand(grasp && grasp.hand ? grasp.hand : {}, size);
    scene.add(handGroup);

    // The final contacts and their friction cones, outside the object (where the finger comes from).
    const contacts = grasp && grasp.contacts ? grasp.contacts : [];
    const mu = data.contact ? Math.min(data.contact.friction, 1e4) : 0, m = (data.contact && data.contact.cone_edges) || 8;
    contacts.forEach((k, finger) => {
      const colour = colours[finger % colours.length];
      const p = vector(object.points[k]), normal = vector(object.normals[k]), t = vector(object.tangents[k]);
      const b = normal.clone().cross(t);
      const ball = new THREE.Mesh(new THREE.SphereGeometry(0.03 * size, 16, 12), new THREE.MeshLambertMaterial({color: colour}));
      ball.position.copy(p);
      scene.add(ball);
      const edges = [];
      for (let j = 0; j < m; ++j) {
        const theta = 2 * Math.PI * j / m;
        const f = normal.clone().add(t.clone().multiplyScalar(mu * Math.cos(theta))).add(b.clone().multiplyScalar(mu * Math.sin(theta))).normalize();
        edges.push(p, p.clone().sub(f.multiplyScalar(0.25 * size)));
      }
      scene.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(edges), new THREE.LineBasicMaterial({color: colour})));
    });

    // The support plane, a square under the object twice its size (environment.plane:
    // normal·x + offset = 0).
    const plane = data.environment && data.environment.plane;
    if (plane) {
      const up = vector(plane.normal);
      const foot = sphere.center.clone().sub(up.clone().multiplyScalar(up.dot(sphere.center) + plane.offset));
      const table = new THREE.Mesh(new THREE.PlaneGeometry(4 * size, 4 * size),
                                   new THREE.MeshLambertMaterial({color: 0xc8b89a, side: THREE.DoubleSide, transparent: true, opacity: 0.6}));
      table.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), up);
      table.position.copy(foot);
      scene.add(table);
    }
    scene.add(new THREE.AmbientLight(0xffffff, 0.45));
    const light = new THREE.DirectionalLight(0xffffff, 0.7);
    light.position.set(1, 0.6, 1.4);
    scene.add(light);
    const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
    renderer.setSize(window.innerWidth, window.innerHeight);
    document.body.appendChild(renderer.domElement);
    const camera = new THREE.PerspectiveCamera(40, window.innerWidth / window.innerHeight, 0.01 * size, 100 * size);
    const centre = sphere.center;
    camera.up.set(0, 0, 1);
    camera.position.set(centre.x + 2.4 * size, centre.y + 1.7 * size, centre.z + 1.4 * size);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.update();
    const draw = () => renderer.render(scene, camera);
    controls.addEventListener('change', draw);
    window.addEventListener('resize', () => {
      camera.aspect = window.innerWidth / window.innerHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(window.innerWidth, window.innerHeight);
      draw();
    });
    // A hand's page: a slider through its rest configuration and starting postures.
    const postures = data.postures || [];
    if (postures.length) {
      const label = document.createElement('label'), slider = document.createElement('input');
      label.style.cssText = 'position:absolute;left:1em;bottom:1em;font:14px sans-serif';
      slider.type = 'range';
      slider.id = 'posture';
      slider.min = 0;
      slider.max = postures.length;
      slider.value = 0;
      const caption = document.createElement('span');
      caption.textContent = 'at rest';
      slider.addEventListener('input', () => {
        const k = Number(slider.value);
        scene.remove(handGroup);
        handGroup = drawHand(k === 0 ? grasp.hand : postures[k - 1].hand, size);
        scene.add(handGroup);
        caption.textContent = k === 0 ? 'at rest' : 'starting posture ' + k + ' of ' + postures.length;
        draw();
      });
      label.append(slider, ' ', caption);
      document.body.appendChild(label);
    }
    draw();
    document.getElementById('digest').textContent = JSON.stringify({status: data.status || 'hand', points: n,
        faces: object ? object.faces.length : 0, contacts: contacts, regions: regions, bodies: drawnBodies,
        normals: drawnNormals, postures: postures.length, plane: !!plane});
    if (document.body.dataset.status !== 'error') document.body.dataset.status = 'drawn';
  } catch (e) {
    fail(e && e.stack ? e.stack : e);
  }
})();
)JS";

}  // namespace

std::optional<ThreeJs> find_three_js(std::string* why) {
  const char* from_environment = std::getenv("REACHGRASP_THREE_JS");
  const fs::path directory = from_environment && *from_environment ? fs::path(from_environment)
                                                                    : fs::path("/usr/share/javascript/three");
  const fs::path library = directory / "three.min.js", controls = directory / "examples/js/controls/OrbitControls.js";
  ThreeJs three;
  if (auto text = read_text(library)) three.library = std::move(*text);
  if (auto text = read_text(controls)) three.controls = std::move(*text);
  if (three.library.empty() || three.controls.empty()) {
    if (why) *why = "three.js not found (" + library.string() + ", " + controls.string() + "; Debian: libjs-three)";
    return std::nullopt;
  }
  return three;
}

std::string render_viewer_html(const std::string& result_json, const ThreeJs& three, const std::string& title) {
  std::string page = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + escape_html(title) +
                     "</title>\n<style>body{margin:0;overflow:hidden;font-family:sans-serif}"
                     "#caption{position:absolute;left:8px;top:6px;font-size:13px}#digest{display:none}</style>\n</head>\n"
                     "<body data-status=\"loading\">\n<div id=\"caption\">" + escape_html(title) +
                     " (drag to turn, scroll to zoom)</div>\n<ul id=\"errors\"></ul>\n<pre id=\"digest\"></pre>\n";
  page += "<script type=\"application/json\" id=\"result\">" + in_script(result_json) + "</script>\n";
  page += "<script>" + in_script(three.library) + "</script>\n";
  page += "<script>" + in_script(three.controls) + "</script>\n";
  page += std::string("<script>") + kViewer + "</script>\n</body></html>\n";
  return page;
}

}  // namespace reachgrasp
