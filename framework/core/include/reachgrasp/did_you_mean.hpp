#pragma once
// Suggestions for a misspelt name: sections, keys, plugins, a URDF's links and joints.

#include <string>
#include <vector>

namespace reachgrasp {

// For a name that is not one of `candidates`: " (did you mean 'x'?)" with the closest
// candidate by edit distance (insertions, deletions, substitutions and swaps of two
// neighbours, case aside) when it is within a third of the name's length (at least 1),
// else "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace reachgrasp
