// std::from_chars for float and double, also where the library lacks it: emscripten's libc++
// (LLVM 14) has only the integer overloads. There strtod/strtof stand in, held to what
// from_chars accepts (no leading space or '+', no hexadecimal; the longest number at the start;
// result_out_of_range when it overflows or underflows). Its "C" locale is the only one there.
#pragma once
#include <charconv>
#include <system_error>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>

namespace ogl {

// The stand-in, built everywhere so that the unit tests hold it to std::from_chars natively.
template <typename T>
std::from_chars_result fromCharsByStrtod(const char* first, const char* last, T& value) {
    std::string text(first, last);  // strtod needs the NUL that [first, last) lacks
    const char* s = text.c_str();
    const char* digits = s + (s[0] == '-' ? 1 : 0);
    if (text.empty() || std::isspace(static_cast<unsigned char>(s[0])) || s[0] == '+' || *digits == '+' ||
        std::isspace(static_cast<unsigned char>(*digits)))
        return {first, std::errc::invalid_argument};
    if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {  // from_chars reads the 0 only
        value = s[0] == '-' ? T(-0.0) : T(0);
        return {first + (digits - s) + 1, std::errc()};
    }
    char* end = nullptr;
    errno = 0;
    T v = sizeof(T) == sizeof(float) ? T(std::strtof(s, &end)) : T(std::strtod(s, &end));
    if (end == s) return {first, std::errc::invalid_argument};
    const char* ptr = first + (end - s);
    if (errno == ERANGE) return {ptr, std::errc::result_out_of_range};
    value = v;
    return {ptr, std::errc()};
}

template <typename T>
std::from_chars_result fromChars(const char* first, const char* last, T& value) {
#ifdef __EMSCRIPTEN__
    return fromCharsByStrtod(first, last, value);
#else
    return std::from_chars(first, last, value);
#endif
}

}  // namespace ogl
