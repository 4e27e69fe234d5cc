// The shortest decimal text of a double, as std::to_chars(first, last, x) writes it, with a
// fast exact route for the magnitudes a sweep writes.
#pragma once

namespace perpgyro::cli {

/// Writes to `out` (at least 32 chars) the text std::to_chars(out, out + 32, x) writes (the
/// shortest form that reads back to x; fixed or scientific notation, whichever is shorter)
/// and returns its end. For 2^-10 <= |x| < 2^53 whose shortest form is in fixed notation
/// with no trailing zeros in its integer part, it is found by exact integer arithmetic
/// (docs/output.md §1.2); every other x goes to std::to_chars.
char* write_shortest(char* out, double x);

}  // namespace perpgyro::cli
