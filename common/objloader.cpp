#include "objloader.hpp"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <sys/mman.h>

#include "framework/from_chars.hpp"
#include "framework/resources.hpp"

// Where the time went, profiled on the 66 MB file of bench/cpu_benchmarks: from_chars for
// every number, the regrowth of every array (a copy, and fresh pages to fault in) and those
// page faults themselves. So the common number forms are read inline, exactly, with the general
// parsers behind them; every array is reserved once, from a quick count of the lines; and the
// big ones ask for huge pages.

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// How the scanner sees a byte: part of a word, a space between words, or the end of the line's
// content ('\n', or '#' which starts a comment anywhere).
enum : uint8_t { kWord = 0, kSpace = 1, kEnd = 2 };
struct CharClasses {
    uint8_t of[256];
    constexpr CharClasses() : of() {
        for (unsigned char c : {' ', '\t', '\r', '\v', '\f'}) of[c] = kSpace;
        of[unsigned('\n')] = kEnd;
        of[unsigned('#')] = kEnd;
    }
};
constexpr CharClasses kClasses;
uint8_t classOf(char c) { return kClasses.of[static_cast<unsigned char>(c)]; }

// A position in the text; `end` is the end of the whole text.
struct Cursor {
    const char* p;
    const char* end;
    // Skips spaces; true when a word starts at p (not a line end, a comment or the end).
    bool atWord() {
        while (p < end && classOf(*p) == kSpace) ++p;
        return p < end && classOf(*p) == kWord;
    }
    const char* wordEnd(const char* q) const {
        while (q < end && classOf(*q) == kWord) ++q;
        return q;
    }
    bool atWordEnd(const char* q) const { return q == end || classOf(*q) != kWord; }
    // To the start of the next line, past any comment.
    void nextLine() {
        if (p < end && *p == '\n') {
            ++p;
            return;
        }
        const void* nl = p < end ? std::memchr(p, '\n', size_t(end - p)) : nullptr;
        p = nl ? static_cast<const char*>(nl) + 1 : end;
    }
};

// Room for n elements in v, whose contents may go (nothing to copy into the new room).
template <typename T>
void reserveFresh(std::vector<T>& v, size_t n) {
    if (v.capacity() >= n) return;
    v.clear();
    v.reserve(n);
}

// A word for an error message, cut short so that a 10 MB word makes a short message.
std::string quote(std::string_view word) {
    const size_t limit = 40;
    if (word.size() > limit) return "'" + std::string(word.substr(0, limit)) + "...'";
    return "'" + std::string(word) + "'";
}

enum class Parsed { ok, malformed, outOfRange };

// A number whose float and double parses both overflowed or underflowed: true when it is tiny.
bool tooSmallForADouble(const char* b, const char* e) {
    const char* exponent = std::find_if(b, e, [](char c) { return c == 'e' || c == 'E'; });
    if (exponent != e) return exponent + 1 < e && exponent[1] == '-';
    if (b < e && *b == '-') ++b;
    for (; b < e && *b != '.'; ++b)
        if (*b != '0') return false;
    return true;
}

// All of `word` as a finite float. Too small for a float reads as zero or a denormal.
Parsed parseFloat(std::string_view word, float& out) {
    const char* b = word.data();
    const char* e = b + word.size();
    if (e - b > 1 && *b == '+' && (isDigit(b[1]) || b[1] == '.')) ++b;  // from_chars takes no '+'
    std::from_chars_result r = ogl::fromChars(b, e, out);
    if (r.ptr != e) return Parsed::malformed;  // "1.2.3", "1e", "abc", ""
    if (r.ec == std::errc()) return std::isfinite(out) ? Parsed::ok : Parsed::outOfRange;  // nan, inf
    if (r.ec != std::errc::result_out_of_range) return Parsed::malformed;
    double d = 0;
    std::from_chars_result rd = ogl::fromChars(b, e, d);
    if (rd.ec == std::errc()) {
        if (std::fabs(d) > double(FLT_MAX)) return Parsed::outOfRange;
        out = float(d);
        return Parsed::ok;
    }
    if (!tooSmallForADouble(b, e)) return Parsed::outOfRange;
    out = *b == '-' ? -0.0f : 0.0f;
    return Parsed::ok;
}

// The exporters' usual "-0.123456": a sign, at most 9 digits around one optional point, no
// exponent. When the digits, as an integer m, are at most 2^24, m and 10^k are both exact
// floats and one IEEE division rounds m / 10^k correctly, so the result is the float
// from_chars gives. Anything else returns false and p stays put. (Plain loops measured faster
// here than 8-byte SWAR digit tricks.)
bool parseShortDecimal(const char*& p, const Cursor& cur, float& out) {
    static const float kPow10[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f};
    const char* q = p;
    const char* const end = cur.end;
    const bool negative = q < end && *q == '-';
    if (q < end && (*q == '-' || *q == '+')) ++q;
    uint32_t m = 0;
    int digits = 0, after = 0;
    for (; q < end && isDigit(*q); ++q, ++digits) m = m * 10 + uint32_t(*q - '0');
    if (q < end && *q == '.') {
        for (++q; q < end && isDigit(*q); ++q, ++digits, ++after) m = m * 10 + uint32_t(*q - '0');
    }
    // More than 9 digits may have wrapped m; those go the slow way, as do "1e5", "1.2.3", ".".
    if (digits == 0 || digits > 9 || m > (1u << 24) || !cur.atWordEnd(q)) return false;
    const float f = float(m) / kPow10[after];
    out = negative ? -f : f;
    p = q;
    return true;
}

// An integer at p (stopping at the first byte that is not a digit); p moves past it.
[[gnu::noinline]] Parsed parseInteger(const char*& p, const char* e, long long& out) {
    const char* b = p;
    if (e - b > 1 && *b == '+' && isDigit(b[1])) ++b;
    std::from_chars_result r = ogl::fromChars(b, e, out);
    if (r.ec == std::errc::invalid_argument) return Parsed::malformed;
    p = r.ptr;
    return r.ec == std::errc() ? Parsed::ok : Parsed::outOfRange;
}

// The common case of parseInteger, an optional '-' and 1 to 9 digits (no overflow possible),
// inline; false for the rest.
[[gnu::always_inline]] inline bool shortInteger(const char*& p, const char* e, long long& out) {
    const char* q = p;
    const bool negative = q < e && *q == '-';
    q += negative;
    if (q == e || !isDigit(*q)) return false;
    uint32_t value = uint32_t(*q++ - '0');
    const char* const limit = e - q > 8 ? q + 8 : e;
    while (q < limit && isDigit(*q)) value = value * 10 + uint32_t(*q++ - '0');
    if (q < e && isDigit(*q)) return false;
    out = negative ? -(long long)value : (long long)value;
    p = q;
    return true;
}

// One face corner: 0-based indices, -1 where the corner has no uv or normal.
struct Corner {
    int32_t v, vt, vn;
};

// What the faces know about one kind of element (v, vt or vn).
struct Kind {
    const char* keyword;
    size_t defined = 0;     // how many the file has defined so far
    long long largest = 0;  // the largest positive index used, checked at the end
    size_t largestLine = 0;
};

enum class Keyword { v, vt, vn, f, other };

class ObjParser {
public:
    ObjParser(std::string_view text, const std::string& name, std::string& error)
        : text_(text), name_(name), error_(error) {}

    bool parse(std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
               std::vector<glm::vec3>& out_normals) {
        if (const void* nul = text_.empty() ? nullptr : std::memchr(text_.data(), '\0', text_.size())) {
            lineNo_ += size_t(std::count(text_.data(), static_cast<const char*>(nul), '\n'));
            return fail("NUL byte: not a text OBJ file");
        }
        reserveElements();
        if (!readAndCheck()) return false;
        lineNo_ = std::max<size_t>(lineNo_ - 1, 1);  // the last line
        if (corners_.empty()) return fail("no faces ('f'): the file has no triangle to draw");
        for (const Kind* kind : {&kv_, &kvt_, &kvn_}) {
            if (kind->largest > (long long)kind->defined) {
                lineNo_ = kind->largestLine;
                return fail("'f': '" + std::string(kind->keyword) + "' index " + std::to_string(kind->largest) +
                            " is past the end (the file has " + std::to_string(kind->defined) + ")");
            }
        }
        std::vector<glm::vec3> smooth;
        if (someNormalMissing_) smoothNormals(smooth);
        write(smooth, out_vertices, out_uvs, out_normals);
        return true;
    }

private:
    bool fail(const std::string& why) {
        error_ = name_ + ":" + std::to_string(lineNo_) + ": " + why;
        return false;
    }

    // The first word of the line at cur.p; cur.p moves past it.
    static Keyword keyword(Cursor& cur) {
        if (!cur.atWord()) return Keyword::other;
        const char* k = cur.p;
        cur.p = cur.wordEnd(k);
        const size_t n = size_t(cur.p - k);
        if (n == 1) return k[0] == 'v' ? Keyword::v : k[0] == 'f' ? Keyword::f : Keyword::other;
        if (n == 2 && k[0] == 'v') return k[1] == 't' ? Keyword::vt : k[1] == 'n' ? Keyword::vn : Keyword::other;
        return Keyword::other;
    }

    // Room for the elements and corners, from the lines that start with "v ", "vt", "vn" and
    // "f " (3 corners each, as a triangle has), so that the arrays do not regrow. Only a hint:
    // lines that start with a space are not counted, and polygons still grow corners_.
    void reserveElements() {
        size_t v = 0, vt = 0, vn = 0, f = 0;
        const char* p = text_.data();
        const char* const end = p + text_.size();
        while (end - p >= 2) {
            if (p[0] == 'v') {
                v += p[1] == ' ' || p[1] == '\t';
                vt += p[1] == 't';
                vn += p[1] == 'n';
            }
            f += p[0] == 'f' && (p[1] == ' ' || p[1] == '\t');
            const void* nl = std::memchr(p, '\n', size_t(end - p));
            if (!nl) break;
            p = static_cast<const char*>(nl) + 1;
        }
        reserveFresh(positions_, v);
        reserveFresh(uvs_, vt);
        reserveFresh(normals_, vn);
        reserveFresh(corners_, 3 * f);
    }

    // The elements into positions_/uvs_/normals_, the checked corners into corners_.
    bool readAndCheck() {
        Cursor cur{text_.data(), text_.data() + text_.size()};
        for (; cur.p < cur.end; ++lineNo_, cur.nextLine()) {
            switch (keyword(cur)) {
            case Keyword::v: {
                float xyz[3];
                if (!numbers(cur, "v", 3, 3, xyz)) return false;
                positions_.emplace_back(xyz[0], xyz[1], xyz[2]);
                kv_.defined = positions_.size();
                break;
            }
            case Keyword::vt: {
                float uv[2] = {0, 0};
                if (!numbers(cur, "vt", 1, 2, uv)) return false;
                // No "uv.y = -uv.y" as upstream has for DDS: our loadDDS flips rows to OpenGL's order.
                uvs_.emplace_back(uv[0], uv[1]);
                kvt_.defined = uvs_.size();
                break;
            }
            case Keyword::vn: {
                float xyz[3];
                if (!numbers(cur, "vn", 3, 3, xyz)) return false;
                normals_.emplace_back(xyz[0], xyz[1], xyz[2]);
                kvn_.defined = normals_.size();
                break;
            }
            case Keyword::f: {
                size_t count = 0;
                if (!face(cur, count)) return false;
                if (count < 3) return fail("'f' needs at least 3 corners, found " + std::to_string(count));
                break;
            }
            case Keyword::other:  // mtllib, usemtl, o, g, s, l, p, vp, ...: no triangles
                break;
            }
        }
        return true;
    }

    // Reads the numbers of a v/vt/vn line: at least `need`, the first `keep` into `out`,
    // the rest checked and ignored.
    bool numbers(Cursor& cur, const char* keyword, int need, int keep, float* out) {
        int count = 0;
        for (; cur.atWord(); ++count) {
            float value = 0;
            if (!parseShortDecimal(cur.p, cur, value)) {
                const std::string_view word(cur.p, size_t(cur.wordEnd(cur.p) - cur.p));
                const Parsed parsed = parseFloat(word, value);
                if (parsed == Parsed::malformed)
                    return fail("'" + std::string(keyword) + "': malformed number " + quote(word));
                if (parsed == Parsed::outOfRange)
                    return fail("'" + std::string(keyword) + "': " + quote(word) + " is not a finite float");
                cur.p = word.data() + word.size();
            }
            if (count < keep) out[count] = value;
        }
        if (count < need)
            return fail("'" + std::string(keyword) + "' needs " + std::to_string(need) +
                        (need == 1 ? " number, found " : " numbers, found ") + std::to_string(count));
        return true;
    }

    // The corners of one face into corners_, fanned as they are read from the first: (0,1,2),
    // (0,2,3), ... `count` gets how many corners it has.
    bool face(Cursor& cur, size_t& count) {
        Corner first{-1, -1, -1}, previous{-1, -1, -1};
        for (; cur.atWord(); ++count) {
            Corner c{-1, -1, -1};
            if (!corner(cur, c)) return false;
            someNormalMissing_ = someNormalMissing_ || c.vn < 0;
            if (count == 0) first = c;
            if (count >= 2) {
                corners_.push_back(first);
                corners_.push_back(previous);
                corners_.push_back(c);
            }
            previous = c;
        }
        return true;
    }

    // One corner at cur.p in any of the forms v, v/vt, v//vn, v/vt/vn; cur.p moves past it.
    bool corner(Cursor& cur, Corner& out) {
        const char* const word = cur.p;
        const char* c = word;
        if (!index(cur, c, kv_, word, out.v)) return false;
        if (c < cur.end && *c == '/') {
            ++c;
            if (c < cur.end && *c == '/') {  // v//vn
                ++c;
                if (!index(cur, c, kvn_, word, out.vn)) return false;
            } else {  // v/vt or v/vt/vn
                if (!index(cur, c, kvt_, word, out.vt)) return false;
                if (c < cur.end && *c == '/') {
                    ++c;
                    if (!index(cur, c, kvn_, word, out.vn)) return false;
                }
            }
        }
        if (!cur.atWordEnd(c)) return malformedCorner(cur, word);
        cur.p = c;
        return true;
    }

    [[gnu::noinline, gnu::cold]] bool malformedCorner(const Cursor& cur, const char* word) {
        return fail("'f': malformed corner " + quote(wordAt(cur, word)));
    }

    static std::string_view wordAt(const Cursor& cur, const char* word) {
        return {word, size_t(cur.wordEnd(word) - word)};
    }

    // Reads one index of the corner starting at `word`, at c, into `out`, 0-based; negative ones
    // count back from kind.defined, positive ones are checked against the final count at the end.
    bool index(const Cursor& cur, const char*& c, Kind& kind, const char* word, int32_t& out) {
        long long i = 0;
        const Parsed parsed = shortInteger(c, cur.end, i) ? Parsed::ok : parseInteger(c, cur.end, i);
        if (parsed == Parsed::ok && i > 0 && i <= INT32_MAX) {
            out = int32_t(i - 1);
            if (i > kind.largest) {
                kind.largest = i;
                kind.largestLine = lineNo_;
            }
            return true;
        }
        if (parsed == Parsed::ok && i < 0 && i >= -(long long)INT32_MAX && -i <= (long long)kind.defined) {
            out = int32_t((long long)kind.defined + i);
            return true;
        }
        return badIndex(cur, kind, word, parsed, i);
    }

    // The message for an index that index() did not take; out of line, so index() stays small.
    [[gnu::noinline, gnu::cold]] bool badIndex(const Cursor& cur, const Kind& kind, const char* word,
                                                Parsed parsed, long long i) {
        if (parsed == Parsed::malformed) return fail("'f': malformed corner " + quote(wordAt(cur, word)));
        const std::string what = "'f': '" + std::string(kind.keyword) + "' index ";
        if (parsed == Parsed::outOfRange || i > INT32_MAX || i < -(long long)INT32_MAX)
            return fail(what + "in " + quote(wordAt(cur, word)) + " is out of range");
        if (i == 0) return fail(what + "0 in " + quote(wordAt(cur, word)) + " (OBJ indices start at 1)");
        return fail(what + std::to_string(i) + " is before the first one (" + std::to_string(kind.defined) +
                    " defined so far)");
    }

    // Smooth normals where the file gives none: each triangle adds its cross product (twice
    // its area, along its normal) to its three positions. Doubles: no overflow from float
    // coordinates, and a zero sum falls back to +Z instead of dividing by zero.
    void smoothNormals(std::vector<glm::vec3>& smooth) {
        std::vector<glm::dvec3> sum(positions_.size(), glm::dvec3(0.0));
        for (size_t t = 0; t < corners_.size(); t += 3) {
            const size_t a = size_t(corners_[t].v), b = size_t(corners_[t + 1].v), c = size_t(corners_[t + 2].v);
            const glm::dvec3 pa(positions_[a]), pb(positions_[b]), pc(positions_[c]);
            const glm::dvec3 n = glm::cross(pb - pa, pc - pa);
            sum[a] += n;
            sum[b] += n;
            sum[c] += n;
        }
        smooth.resize(positions_.size());
        for (size_t i = 0; i < positions_.size(); ++i) {
            const double length = glm::length(sum[i]);
            smooth[i] = length > 0.0 && std::isfinite(length) ? glm::vec3(sum[i] / length) : glm::vec3(0, 0, 1);
        }
    }

    // The corners into the outputs. A reused output keeps its room, and resize zeroes only
    // what it adds; every element is then written.
    void write(const std::vector<glm::vec3>& smooth, std::vector<glm::vec3>& out_vertices,
               std::vector<glm::vec2>& out_uvs, std::vector<glm::vec3>& out_normals) const {
        const size_t n = corners_.size();
        reserveFresh(out_vertices, n);
        reserveFresh(out_uvs, n);
        reserveFresh(out_normals, n);
        out_vertices.resize(n);
        out_uvs.resize(n);
        out_normals.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const Corner& c = corners_[i];
            out_vertices[i] = positions_[size_t(c.v)];
            out_uvs[i] = c.vt >= 0 ? uvs_[size_t(c.vt)] : glm::vec2(0.0f);
            out_normals[i] = c.vn >= 0 ? normals_[size_t(c.vn)] : smooth[size_t(c.v)];
        }
    }

    std::string_view text_;
    const std::string& name_;
    std::string& error_;
    size_t lineNo_ = 1;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<glm::vec2> uvs_;
    std::vector<Corner> corners_;
    Kind kv_{"v"}, kvt_{"vt"}, kvn_{"vn"};
    bool someNormalMissing_ = false;
};

}  // namespace

namespace ogl {

bool parseOBJ(std::string_view text, const std::string& name, std::vector<glm::vec3>& out_vertices,
              std::vector<glm::vec2>& out_uvs, std::vector<glm::vec3>& out_normals, std::string& error) {
    return ObjParser(text, name, error).parse(out_vertices, out_uvs, out_normals);
}

}  // namespace ogl

bool loadOBJ(const char* path, std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
             std::vector<glm::vec3>& out_normals) {
    if (!path || !*path) {
        std::fprintf(stderr, "loadOBJ: no file name\n");
        return false;
    }
    std::string found = ogl::findResourceOrComplain(path);
    if (found.empty()) return false;
    ogl::MappedFile file;
    std::string error;
    if (!file.open(found, error) || !ogl::parseOBJ(file.view(), found, out_vertices, out_uvs, out_normals, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    return true;
}
