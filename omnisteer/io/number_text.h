#pragma once
/// @file
/// Numbers as text for the result files: 9 significant digits, the shortest form of
/// printf's "%.9g" (the text of std::to_chars(…, std::chars_format::general, 9)), written
/// several times faster than to_chars for the values a run produces.

#include <cstddef>

namespace omnisteer::io {

/// Room `FormatGeneral9` needs at `first`: it writes in fixed-length pieces and may leave
/// scratch characters after the end it returns (the text itself is at most 16 characters).
inline constexpr std::size_t kGeneral9MaxChars = 32;

/// Writes `value` with 9 significant digits, exactly as std::to_chars(first, last, value,
/// std::chars_format::general, 9) does (also "nan", "inf"), and returns the end of the text;
/// `first` needs kGeneral9MaxChars of room.
///
/// Method: the decimal exponent from the binary one, m = |value|·10^(8−e) rounded to the
/// 9-digit integer, digits by two-digit steps. m carries at most 1.5 ulp of error (the power
/// of ten and the product), far below its 0.5 unit rounding step; where m lies within 1e-6
/// of a rounding boundary (and for subnormal or extreme exponents) the text is to_chars's
/// own, so the result is the correctly rounded one in every case.
char* FormatGeneral9(char* first, double value) noexcept;

}  // namespace omnisteer::io
