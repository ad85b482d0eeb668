#pragma once
// Strict parsing of command-line values shared by the front ends (and fuzzed by fuzz/), and
// the exact formatting that reads back. Every parsing problem is an InputError naming the option.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace gvdx {

/// "a,b,,c" -> {"a", "b", "", "c"}; "" -> {""}.
std::vector<std::string> splitCommas(const std::string& text);

/// --robots K,...: team sizes from 1 to 8 (an InputError names the bad entry).
std::vector<int> parseTeamSizes(const std::string& text);

/// Parses "a,b[,c...]" into exactly `count` finite numbers (or count - 1 when the last one may
/// be omitted and defaults to 0). `what` names the option in errors.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const char* what,
                                 bool last_optional = false);

/// The shortest decimal text that reads back as exactly `v` (std::to_chars), with ".0" added to
/// a whole number so that YAML keeps it a float: "0.1", "404.66666666666663", "2.0". Printed
/// command lines use it so that a run they rerun is the same run, bit for bit.
std::string formatDouble(double v);

/// "a,b,c" of formatDouble texts: what parseNumbers reads back exactly (a --start X,Y,YAW).
std::string formatNumbers(std::initializer_list<double> values);

}  // namespace gvdx
