// The name a user most likely meant: for "did you mean ...?" in the messages about an unknown
// command, option or case key.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace flexwave {

// The edit distance: insertions, deletions, substitutions of one character and swaps of two
// neighbouring characters, one edit each (the optimal-string-alignment distance).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `given` by edit distance, when it is near enough to be a typing
// mistake (at most 1 edit for names of up to 4 characters, 2 up to 8, else 3) and not equal to
// it; empty when none is. Ties go to the first candidate.
std::string nearest_name(std::string_view given, const std::vector<std::string>& candidates);

}  // namespace flexwave
