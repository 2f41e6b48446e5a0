#pragma once
// The numbers the panel and the in-view texts show. A number is normalised before it is formatted:
// shown(v, decimals) is +0 where printf would write v as a zero of that precision, so a rotation that is
// exactly 0 on paper (a −1e-17 in the computer) reads "0.000" or "+0.000", never "-0.000", which would
// read as a real sign on a projector. Every signed value formatted with %f passes through it; the
// formatting itself is plain printf.
#include <cstdarg>
#include <cstddef>
#include <string>

#define ORIENTLAB_PRINTF(f, a) __attribute__((format(printf, f, a)))

namespace app::ui {

// v, or +0 when %.{decimals}f would print it as a negative zero (a negative v above minus half a unit of
// the last place, −0 itself). Other values are returned as they are, so printf rounds them as it always does.
double shown(double v, int decimals);

int format(char* out, std::size_t size, const char* fmt, ...) ORIENTLAB_PRINTF(3, 4);  // std::snprintf
std::string str(const char* fmt, ...) ORIENTLAB_PRINTF(1, 2);                         // the same, any length
std::string vstr(const char* fmt, va_list ap);                                        // (str's own)

}  // namespace app::ui
