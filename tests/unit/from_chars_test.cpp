// ogl::fromChars: std::from_chars natively; in the web build (whose libc++ has no floating-point
// from_chars) strtod stands in, held here to what from_chars does on the same text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "common/framework/from_chars.hpp"

template <typename T>
static void expectSameAsFromChars(const char* text) {
    const char* end = text + std::strlen(text);
    T expected = T(12345), actual = T(12345);
    std::from_chars_result want = std::from_chars(text, end, expected);
    std::from_chars_result got = ogl::fromCharsByStrtod(text, end, actual);
    EXPECT_EQ(got.ptr - text, want.ptr - text) << "'" << text << "'";
    EXPECT_EQ(int(got.ec), int(want.ec)) << "'" << text << "'";
    if (want.ec == std::errc()) {
        if (std::isnan(expected)) EXPECT_TRUE(std::isnan(actual)) << "'" << text << "'";
        else EXPECT_EQ(actual, expected) << "'" << text << "'";
    }
}

TEST(FromChars, StrtodStandInReadsWhatFromCharsReads) {
    for (const char* text : {"0", "1", "-2.5", "3.25e2", "1e", "1e+", "1.5.2", ".5", "5.", "-.5e-3", "1e38", "1e39",
                             "1e-50", "1e400", "-1e400", "1e-400", "inf", "-inf", "nan", "infinity", "0x10", "-0x1p3",
                             "+1", " 1", "- 1", "abc", "", "-", "12abc", "0.1000000000000000055511151231257827"}) {
        expectSameAsFromChars<float>(text);
        expectSameAsFromChars<double>(text);
    }
}
