#!/usr/bin/env bash
# An out-of-tree hand plugin (examples/out_of_tree_hand) builds against the INSTALLED
# reachgrasp package and runs an experiment with the INSTALLED command.
#
#   tests/out_of_tree_plugin.sh SOURCE_DIR BINARY_DIR
#
# BINARY_DIR is an already-built reachgrasp build tree. It is installed into a fresh
# temporary prefix, the example is configured with find_package(reachgrasp) against
# that prefix only, built, listed by `reachgrasp plugins` and run.
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 SOURCE_DIR BINARY_DIR" >&2
  exit 2
fi
source_dir=$(cd "$1" && pwd)
binary_dir=$(cd "$2" && pwd)
example="$source_dir/examples/out_of_tree_hand"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/reachgrasp_out_of_tree.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

fail() {
  echo "FAIL (out_of_tree_plugin): $*" >&2
  exit 1
}
step() { echo "== $*"; }

step "install $binary_dir into $tmp/prefix"
cmake --install "$binary_dir" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 ||
  { cat "$tmp/install.log" >&2; fail "cmake --install of the build tree failed"; }
command="$tmp/prefix/bin/reachgrasp"
[[ -x "$command" ]] || fail "the install has no executable bin/reachgrasp"

step "the install's own parts: share/, the plugins' library path, --version"
share="$tmp/prefix/share/reachgrasp"
papers=("$share"/experiments/paper/*.ini)
[[ ${#papers[@]} -ge 6 && -f "${papers[0]}" ]] || fail "the install has no share/reachgrasp/experiments/paper/*.ini"
[[ -f "$share/hands/barrett/hand.ini" && -f "$share/examples/out_of_tree_hand/CMakeLists.txt" ]] ||
  fail "the install has no share/reachgrasp/hands or share/reachgrasp/examples"
plugins=("$tmp/prefix"/lib*/reachgrasp/plugins/*.so)
[[ -f "${plugins[0]}" ]] || fail "the install has no plugins under lib*/reachgrasp/plugins"
for plugin in "${plugins[@]}"; do
  # With no LD_LIBRARY_PATH: each plugin finds libreachgrasp by its own RPATH.
  libraries=$(env -u LD_LIBRARY_PATH ldd "$plugin")
  grep -q "not found" <<<"$libraries" && fail "ldd $plugin: $(grep 'not found' <<<"$libraries")"
  grep -q "libreachgrasp.so.* => $tmp/prefix/" <<<"$libraries" ||
    fail "ldd $plugin does not resolve libreachgrasp in the install: $libraries"
done
version=$(env -u REACHGRASP_PLUGIN_PATH "$command" --version)
grep -qxF "prefix: $tmp/prefix" <<<"$version" || fail "--version does not name the prefix $tmp/prefix: $version"
grep -qxF "experiments: $share/experiments" <<<"$version" || fail "--version does not name $share/experiments: $version"
grep -qE "^plugin path: $tmp/prefix/lib[^ ]*/reachgrasp/plugins$" <<<"$version" ||
  fail "--version does not name the installed plugin directory: $version"

step "run the installed paper example with the installed command, no plugin path"
(cd "$tmp" && env -u REACHGRASP_PLUGIN_PATH "$command" run "$share/experiments/paper/ex1a_rectangle_open6.1.ini" \
   --out "$tmp/ex1a" >/dev/null) || fail "the installed command did not find ex1a's grasp from share/"
grep -Eq '^ *"status": *"found"' "$tmp/ex1a/result.json" || fail "ex1a from share/: not found"

step "configure the example against the installed package"
# Only the temporary prefix: the example must not pick up the build tree's package.
cmake -S "$example" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
      >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log" >&2; fail "configuring the example with find_package(reachgrasp) failed"; }
found_dir=$(sed -n 's/^reachgrasp_DIR:PATH=//p' "$tmp/build/CMakeCache.txt")
[[ "$found_dir" == "$tmp/prefix/"* ]] ||
  fail "find_package(reachgrasp) found '$found_dir', not the temporary install in $tmp/prefix"

step "build the example"
cmake --build "$tmp/build" -j2 >"$tmp/build.log" 2>&1 ||
  { cat "$tmp/build.log" >&2; fail "building the example plugin against the installed package failed"; }
plugin="$tmp/build/plugins/libreachgrasp_hand_parallel_jaw.so"
[[ -f "$plugin" ]] || fail "the example did not produce $plugin"

# Run the installed command only: no plugin path from the environment, and not from
# the build tree.
unset REACHGRASP_PLUGIN_PATH
cd "$tmp"

step "list plugins with the installed command"
listing=$("$command" plugins --plugin-path "$tmp/build/plugins" 2>&1) ||
  { echo "$listing" >&2; fail "'reachgrasp plugins --plugin-path $tmp/build/plugins' failed"; }
echo "$listing"
for entry in "hand] plugin = parallel_jaw" "hand] plugin = two_finger_opening" \
             "fc_test] plugin = qhull" "sampler] plugin = grid" "ik] plugin = closed_form"; do
  grep -qF "[$entry" <<<"$listing" || fail "'reachgrasp plugins' does not list [$entry"
done
grep -qF "$tmp/prefix/" <<<"$listing" ||
  fail "'reachgrasp plugins' does not show the installed plugins under $tmp/prefix"
if grep -qF "$binary_dir/" <<<"$listing"; then
  fail "the installed command loads plugins from the build tree $binary_dir"
fi

step "run the example experiment with the installed command"
status=0
"$command" run "$example/rectangle_parallel_jaw.ini" --plugin-path "$tmp/build/plugins" \
  --out "$tmp/out" || status=$?
[[ $status -eq 0 ]] || fail "'reachgrasp run rectangle_parallel_jaw.ini' exited with $status, expected 0 (found)"
result="$tmp/out/result.json"
[[ -f "$result" ]] || fail "no result.json in $tmp/out"
grep -Eq '^ *"status": *"found"' "$result" || fail "result.json has no \"status\": \"found\""
tr -d ' \n' <"$result" | grep -qF '"fingers":["left_jaw","right_jaw"]' ||
  fail "result.json has no \"fingers\": [\"left_jaw\", \"right_jaw\"] (the example hand's fingers)"
grep -qF '"plugin": "parallel_jaw"' "$result" || fail "result.json does not record [hand] plugin = parallel_jaw"

echo "PASS (out_of_tree_plugin): the example plugin builds against the installed package and finds a grasp"
