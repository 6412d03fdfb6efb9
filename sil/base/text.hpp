// Text helpers of the command lines and the sweep files: the one number parser (a whole string,
// finite, no trailing bytes), the one shortest round-trip number format, trim and split.
#pragma once

#include <string>
#include <vector>

namespace sil {

/// s without leading / trailing blanks (space, tab, CR, LF).
std::string trim(const std::string& s);
/// Splits at every `sep`, trimming each part ("a, b" -> {"a", "b"}; "" -> {""}).
std::vector<std::string> split(const std::string& s, char sep);
/// Parses the whole (trimmed) text as a finite double; false for anything else.
bool parse_double(const std::string& text, double* out);
/// Parses the whole (trimmed) text as a base-10 integer within [lo, hi]; false otherwise.
bool parse_int(const std::string& text, long long lo, long long hi, long long* out);
/// Shortest text that parses back to the same double ("0.1", "-300", "1e-09").
std::string format_number(double v);
/// s with every byte outside printable ASCII written as \xNN (for messages quoting input).
std::string printable(const std::string& s);
/// printable() of at most `limit` bytes of s, the rest counted ("xxxx... (100000 bytes)"): what a
/// one-line message echoes of an input.
std::string quoted_for_message(const std::string& s, std::size_t limit);
/// Shortest text that parses back to the same float ("-0.7", "5.5").
std::string format_float(float v);

}  // namespace sil
