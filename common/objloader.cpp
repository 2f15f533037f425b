#include "objloader.hpp"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "resources.hpp"

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The words of one line, its comment already cut off.
struct Words {
    const char* p;
    const char* end;
    std::string_view next() {
        while (p < end && isSpace(*p)) ++p;
        const char* start = p;
        while (p < end && !isSpace(*p)) ++p;
        return {start, size_t(p - start)};
    }
};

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
    std::from_chars_result r = std::from_chars(b, e, out);
    if (r.ptr != e) return Parsed::malformed;  // "1.2.3", "1e", "abc", ""
    if (r.ec == std::errc()) return std::isfinite(out) ? Parsed::ok : Parsed::outOfRange;  // nan, inf
    if (r.ec != std::errc::result_out_of_range) return Parsed::malformed;
    double d = 0;
    std::from_chars_result rd = std::from_chars(b, e, d);
    if (rd.ec == std::errc()) {
        if (std::fabs(d) > double(FLT_MAX)) return Parsed::outOfRange;
        out = float(d);
        return Parsed::ok;
    }
    if (!tooSmallForADouble(b, e)) return Parsed::outOfRange;
    out = *b == '-' ? -0.0f : 0.0f;
    return Parsed::ok;
}

// An integer at p (stopping at '/' or the end); p moves past it.
Parsed parseInteger(const char*& p, const char* e, long long& out) {
    const char* b = p;
    if (e - b > 1 && *b == '+' && isDigit(b[1])) ++b;
    std::from_chars_result r = std::from_chars(b, e, out);
    if (r.ec == std::errc::invalid_argument) return Parsed::malformed;
    p = r.ptr;
    return r.ec == std::errc() ? Parsed::ok : Parsed::outOfRange;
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

}  // namespace

namespace ogl {

bool parseOBJ(std::string_view text, const std::string& name, std::vector<glm::vec3>& out_vertices,
              std::vector<glm::vec2>& out_uvs, std::vector<glm::vec3>& out_normals, std::string& error) {
    size_t lineNo = 1;
    auto fail = [&](const std::string& why) {
        error = name + ":" + std::to_string(lineNo) + ": " + why;
        return false;
    };
    const char* p = text.data();
    const char* const end = p + text.size();
    if (const void* nul = text.empty() ? nullptr : std::memchr(p, '\0', text.size())) {
        lineNo += size_t(std::count(p, static_cast<const char*>(nul), '\n'));
        return fail("NUL byte: not a text OBJ file");
    }

    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<Corner> corners;  // 3 per triangle
    bool someNormalMissing = false;
    Kind kv{"v"}, kvt{"vt"}, kvn{"vn"};

    // Reads the numbers of a v/vt/vn line: at least `need`, the first `keep` into `out`,
    // the rest checked and ignored.
    auto numbers = [&](Words& words, const char* keyword, int need, int keep, float* out) {
        int count = 0;
        for (std::string_view word = words.next(); !word.empty(); word = words.next(), ++count) {
            float value = 0;
            Parsed parsed = parseFloat(word, value);
            if (parsed == Parsed::malformed) return fail("'" + std::string(keyword) + "': malformed number " + quote(word));
            if (parsed == Parsed::outOfRange)
                return fail("'" + std::string(keyword) + "': " + quote(word) + " is not a finite float");
            if (count < keep) out[count] = value;
        }
        if (count < need)
            return fail("'" + std::string(keyword) + "' needs " + std::to_string(need) +
                        (need == 1 ? " number, found " : " numbers, found ") + std::to_string(count));
        return true;
    };

    // Reads one index of a corner at c into `out`, 0-based; negative ones count back from
    // kind.defined, positive ones are checked against the final count at the end.
    auto index = [&](const char*& c, const char* e, Kind& kind, std::string_view word, int32_t& out) {
        long long i = 0;
        Parsed parsed = parseInteger(c, e, i);
        if (parsed == Parsed::malformed) return fail("'f': malformed corner " + quote(word));
        auto what = [&] { return "'f': '" + std::string(kind.keyword) + "' index "; };  // only on errors
        if (parsed == Parsed::outOfRange || i > INT32_MAX || i < -(long long)INT32_MAX)
            return fail(what() + "in " + quote(word) + " is out of range");
        if (i == 0) return fail(what() + "0 in " + quote(word) + " (OBJ indices start at 1)");
        if (i < 0) {
            if (-i > (long long)kind.defined)
                return fail(what() + std::to_string(i) + " is before the first one (" + std::to_string(kind.defined) +
                            " defined so far)");
            out = int32_t((long long)kind.defined + i);
        } else {
            out = int32_t(i - 1);
            if (i > kind.largest) {
                kind.largest = i;
                kind.largestLine = lineNo;
            }
        }
        return true;
    };

    for (; p < end; ++lineNo) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!eol) eol = end;
        const char* hash = static_cast<const char*>(std::memchr(p, '#', size_t(eol - p)));
        Words words{p, hash ? hash : eol};
        p = eol < end ? eol + 1 : end;
        std::string_view keyword = words.next();

        if (keyword == "v") {
            float xyz[3];
            if (!numbers(words, "v", 3, 3, xyz)) return false;
            positions.emplace_back(xyz[0], xyz[1], xyz[2]);
            kv.defined = positions.size();
        } else if (keyword == "vt") {
            float uv[2] = {0, 0};
            if (!numbers(words, "vt", 1, 2, uv)) return false;
            // No "uv.y = -uv.y" as upstream has for DDS: our loadDDS flips rows to OpenGL's order.
            uvs.emplace_back(uv[0], uv[1]);
            kvt.defined = uvs.size();
        } else if (keyword == "vn") {
            float xyz[3];
            if (!numbers(words, "vn", 3, 3, xyz)) return false;
            normals.emplace_back(xyz[0], xyz[1], xyz[2]);
            kvn.defined = normals.size();
        } else if (keyword == "f") {
            // Fanned as it is read, from the first corner: (0,1,2), (0,2,3), ...
            Corner first{-1, -1, -1}, previous{-1, -1, -1};
            size_t count = 0;
            for (std::string_view word = words.next(); !word.empty(); word = words.next(), ++count) {
                Corner corner{-1, -1, -1};
                const char* c = word.data();
                const char* e = c + word.size();
                if (!index(c, e, kv, word, corner.v)) return false;
                if (c < e && *c == '/') {
                    ++c;
                    if (c < e && *c == '/') {  // v//vn
                        ++c;
                        if (!index(c, e, kvn, word, corner.vn)) return false;
                    } else {  // v/vt or v/vt/vn
                        if (!index(c, e, kvt, word, corner.vt)) return false;
                        if (c < e && *c == '/') {
                            ++c;
                            if (!index(c, e, kvn, word, corner.vn)) return false;
                        }
                    }
                }
                if (c != e) return fail("'f': malformed corner " + quote(word));
                someNormalMissing = someNormalMissing || corner.vn < 0;
                if (count == 0) first = corner;
                if (count >= 2) corners.insert(corners.end(), {first, previous, corner});
                previous = corner;
            }
            if (count < 3) return fail("'f' needs at least 3 corners, found " + std::to_string(count));
        }
        // Anything else (mtllib, usemtl, o, g, s, l, p, vp, ...) does not change the triangles.
    }

    lineNo = std::max<size_t>(lineNo - 1, 1);  // the last line
    if (corners.empty()) return fail("no faces ('f'): the file has no triangle to draw");
    for (const Kind* kind : {&kv, &kvt, &kvn}) {
        if (kind->largest > (long long)kind->defined) {
            lineNo = kind->largestLine;
            return fail("'f': '" + std::string(kind->keyword) + "' index " + std::to_string(kind->largest) +
                        " is past the end (the file has " + std::to_string(kind->defined) + ")");
        }
    }

    // Smooth normals where the file gives none: each triangle adds its cross product (twice
    // its area, along its normal) to its three positions. Doubles: no overflow from float
    // coordinates, and a zero sum falls back to +Z instead of dividing by zero.
    std::vector<glm::vec3> smooth;
    if (someNormalMissing) {
        std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
        for (size_t t = 0; t < corners.size(); t += 3) {
            glm::dvec3 a(positions[size_t(corners[t].v)]);
            glm::dvec3 b(positions[size_t(corners[t + 1].v)]);
            glm::dvec3 c(positions[size_t(corners[t + 2].v)]);
            glm::dvec3 n = glm::cross(b - a, c - a);
            for (size_t k = 0; k < 3; ++k) sum[size_t(corners[t + k].v)] += n;
        }
        smooth.resize(positions.size());
        for (size_t i = 0; i < positions.size(); ++i) {
            double length = glm::length(sum[i]);
            smooth[i] = length > 0.0 && std::isfinite(length) ? glm::vec3(sum[i] / length) : glm::vec3(0, 0, 1);
        }
    }

    out_vertices.clear();
    out_uvs.clear();
    out_normals.clear();
    out_vertices.reserve(corners.size());
    out_uvs.reserve(corners.size());
    out_normals.reserve(corners.size());
    for (const Corner& c : corners) {
        out_vertices.push_back(positions[size_t(c.v)]);
        out_uvs.push_back(c.vt >= 0 ? uvs[size_t(c.vt)] : glm::vec2(0.0f));
        out_normals.push_back(c.vn >= 0 ? normals[size_t(c.vn)] : smooth[size_t(c.v)]);
    }
    return true;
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
