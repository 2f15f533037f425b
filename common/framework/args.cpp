#include "args.hpp"
#include "from_chars.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

namespace ogl {

const char* backendName(Backend b) {
    switch (b) {
        case Backend::Window: return "window";
        case Backend::Egl: return "egl";
        case Backend::OSMesa: return "osmesa";
        case Backend::Web: return "web";
    }
    return "?";
}

// ---------------------------------------------------------------------------------------------
// Numbers.

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

bool parseNumber(const std::string& s, double& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    if (*first == '+') ++first;  // from_chars takes no '+'
    auto [end, ec] = fromChars(first, s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

bool parseInt(const std::string& s, long long& out) {
    if (s.empty()) return false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

bool parseNumberList(const std::string& s, std::vector<double>& out, size_t expectCount) {
    out.clear();
    size_t start = 0;
    while (true) {
        size_t comma = s.find(',', start);
        double v;
        if (!parseNumber(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start), v))
            return false;
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return expectCount == 0 || out.size() == expectCount;
}

// ---------------------------------------------------------------------------------------------
// Knobs: declarations and the one check of a value, for the command line, --set and the overlay.

static Knob makeKnob(Knob::Kind kind, std::string name, std::string def, std::string help) {
    Knob k;
    k.kind = kind;
    k.name = std::move(name);
    k.defaultValue = std::move(def);
    k.help = std::move(help);
    return k;
}

Knob Knob::flag(std::string name, std::string help) {
    return makeKnob(Kind::Flag, std::move(name), "off", std::move(help));
}

Knob Knob::choice(std::string name, std::string def, std::string help, std::vector<std::string> choices) {
    Knob k = makeKnob(Kind::Choice, std::move(name), std::move(def), std::move(help));
    k.choices = std::move(choices);
    return k;
}

Knob Knob::number(std::string name, double def, std::string help, double min, double max) {
    Knob k = makeKnob(Kind::Number, std::move(name), formatNumber(def), std::move(help));
    k.min = min;
    k.max = max;
    return k;
}

Knob Knob::integer(std::string name, long long def, std::string help, long long min, long long max) {
    Knob k = number(std::move(name), double(def), std::move(help), double(min), double(max));
    k.whole = true;
    return k;
}

Knob Knob::text(std::string name, std::string def, std::string help, std::function<bool(const std::string&)> valid,
                std::vector<std::string> examples) {
    Knob k = makeKnob(Kind::Text, std::move(name), std::move(def), std::move(help));
    k.valid = std::move(valid);
    k.examples = std::move(examples);
    return k;
}

Knob Knob::vec3(std::string name, std::string def, std::string help, double min, double max) {
    Knob k = makeKnob(Kind::Vec3, std::move(name), std::move(def), std::move(help) + ", as x,y,z");
    k.min = min;
    k.max = max;
    return k;
}

static std::string choiceList(const Knob& k) {
    std::string list;
    for (const std::string& c : k.choices) list += (list.empty() ? "" : "|") + c;
    return list;
}

std::string checkKnobValue(const Knob& k, const std::string& v) {
    double d = 0;
    std::vector<double> xyz;
    switch (k.kind) {
        case Knob::Kind::Flag:
            if (v != "on" && v != "off") return "expects on or off, got '" + v + "'";
            return "";
        case Knob::Kind::Choice:
            for (const std::string& c : k.choices)
                if (c == v) return "";
            return "expects " + choiceList(k) + ", got '" + v + "'";
        case Knob::Kind::Number:
            if (!parseNumber(v, d) || d < k.min || d > k.max || (k.whole && d != std::floor(d)))
                return std::string("expects ") + (k.whole ? "a whole number" : "a number") + " from " +
                       formatNumber(k.min) + " to " + formatNumber(k.max) + ", got '" + v + "'";
            return "";
        case Knob::Kind::Vec3:
            if (!parseNumberList(v, xyz, 3)) return "expects x,y,z, got '" + v + "'";
            if (k.min < k.max)
                for (double c : xyz)
                    if (c < k.min || c > k.max)
                        return "expects x,y,z each from " + formatNumber(k.min) + " to " + formatNumber(k.max) +
                               ", got '" + v + "'";
            return "";
        case Knob::Kind::Text:
            if (k.valid && !k.valid(v)) return "expects " + k.help + ", got '" + v + "'";
            return "";
    }
    return "";
}

// ---------------------------------------------------------------------------------------------
// The command line.

namespace {

// One argument being read: "--name", "--name=value" or "--name value".
struct Arg {
    std::string name, value;
    bool hasValue = false;
};

class Parser {
public:
    Parser(const std::vector<std::string>& args, const std::vector<Knob>& knobs, Options& o)
        : args_(args), knobs_(knobs), o_(o) {}

    // False with a one-line error at the first bad argument.
    bool run(std::string& error) {
        for (i_ = 0; i_ < args_.size(); ++i_) {
            Arg a;
            if (!split(args_[i_], a, error)) return false;
            bool known = false;
            if (!sharedFlag(a, known, error)) return false;
            if (!known && !knobFlag(a, error)) return false;
        }
        return crossChecks(error);
    }

private:
    bool split(const std::string& arg, Arg& a, std::string& error) const {
        if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
            error = "unexpected argument '" + arg + "'";
            return false;
        }
        size_t eq = arg.find('=');
        a.name = arg.substr(0, eq);
        if (eq != std::string::npos) a.value = arg.substr(eq + 1), a.hasValue = true;
        return true;
    }

    // The flag's value: after '=' or the next argument.
    bool value(Arg& a, std::string& error) {
        if (a.hasValue) return true;
        if (i_ + 1 >= args_.size()) {
            error = a.name + " needs a value";
            return false;
        }
        a.value = args_[++i_];
        return a.hasValue = true;
    }

    static bool noValue(const Arg& a, std::string& error) {
        if (a.hasValue) error = a.name + " takes no value";
        return !a.hasValue;
    }

    static bool wholeNumber(const Arg& a, long long lo, long long hi, long long& out, std::string& error) {
        if (!parseInt(a.value, out) || out < lo || out > hi) {
            error = a.name + " expects a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                    ", got '" + a.value + "'";
            return false;
        }
        return true;
    }

    static bool onOff(const Arg& a, int& out, std::string& error) {
        if (a.value != "on" && a.value != "off") {
            error = a.name + " expects on or off, got '" + a.value + "'";
            return false;
        }
        out = a.value == "on" ? 1 : 0;
        return true;
    }

    // The flags every lesson takes (DESIGN §4). `known` says whether `a` is one of them.
    bool sharedFlag(Arg& a, bool& known, std::string& error) {
        known = true;
        long long n = 0;
        const std::string& f = a.name;
        if (f == "--help" || f == "--verbose" || f == "--benchmark" || f == "--stats" || f == "--gpu" ||
            f == "--software" || f == "--list-knobs" || f == "--help-markdown") {
            if (!noValue(a, error)) return false;
            bool& target = f == "--help" ? o_.help : f == "--verbose" ? o_.verbose : f == "--benchmark" ? o_.benchmark
                           : f == "--stats" ? o_.stats : f == "--gpu" ? o_.gpu : f == "--software" ? o_.software
                           : f == "--list-knobs" ? o_.listKnobs : o_.helpMarkdown;
            target = true;
            return true;
        }
        static const char* const withValue[] = {"--warmup", "--backend", "--size", "--frames", "--dt", "--msaa",
                                                 "--vsync", "--ui", "--screenshot", "--assets", "--seed", "--set"};
        bool takesValue = false;
        for (const char* w : withValue) takesValue |= f == w;
        if (!takesValue) return known = false, true;
        if (!value(a, error)) return false;
        const std::string& v = a.value;
        if (f == "--warmup") return wholeNumber(a, 0, 100000000, n, error) && (o_.warmup = int(n), true);
        if (f == "--frames") return wholeNumber(a, 1, 100000000, n, error) && (o_.frames = int(n), true);
        if (f == "--msaa") return wholeNumber(a, 0, 32, n, error) && (o_.msaa = int(n), true);
        if (f == "--seed") return wholeNumber(a, 0, 4294967295LL, n, error) && (o_.seed = uint32_t(n), true);
        if (f == "--vsync") return onOff(a, o_.vsync, error);
        if (f == "--ui") return onOff(a, o_.ui, error);
        if (f == "--backend") return backend(v, error);
        if (f == "--size") return size(v, error);
        if (f == "--dt") return dt(v, error);
        if (f == "--set") return set(v, error);
        std::string& path = f == "--screenshot" ? o_.screenshot : o_.assets;
        path = v;
        if (path.empty()) error = f == "--screenshot" ? "--screenshot needs a file name" : "--assets needs a folder";
        return !path.empty();
    }

    bool backend(const std::string& v, std::string& error) {
#ifdef __EMSCRIPTEN__
        if (v == "web") return o_.backend = Backend::Web, true;
        return error = "--backend: the web build renders only into its page (web), got '" + v + "'", false;
#endif
        if (v == "window") o_.backend = Backend::Window;
        else if (v == "egl") o_.backend = Backend::Egl;
        else if (v == "osmesa") o_.backend = Backend::OSMesa;
        else return error = "--backend expects window, egl or osmesa, got '" + v + "'", false;
        return true;
    }

    bool size(const std::string& v, std::string& error) {
        size_t x = v.find('x');
        long long w = 0, h = 0;
        if (x == std::string::npos || !parseInt(v.substr(0, x), w) || !parseInt(v.substr(x + 1), h) || w < 1 ||
            h < 1 || w > 16384 || h > 16384)
            return error = "--size expects WxH with each side from 1 to 16384, got '" + v + "'", false;
        o_.width = int(w);
        o_.height = int(h);
        return true;
    }

    bool dt(const std::string& v, std::string& error) {
        double d;
        if (!parseNumber(v, d) || d < 0 || d > 3600) return error = "--dt expects seconds from 0 to 3600, got '" + v + "'", false;
        o_.dt = d;
        o_.dtGiven = true;
        return true;
    }

    // --set NAME=VALUE@FRAME: a knob of this lesson, a value it allows, a frame number.
    bool set(const std::string& v, std::string& error) {
        size_t eq = v.find('='), at = v.rfind('@');
        long long frame = 0;
        if (eq == std::string::npos || at == std::string::npos || at < eq || !parseInt(v.substr(at + 1), frame) ||
            frame < 0 || frame > 100000000)
            return error = "--set expects NAME=VALUE@FRAME, got '" + v + "'", false;
        ScheduledSet s{v.substr(0, eq), v.substr(eq + 1, at - eq - 1), int(frame)};
        const Knob* k = knob(s.name);
        if (!k) return error = "--set " + v + ": this lesson has no knob '" + s.name + "'", false;
        if (k->kind == Knob::Kind::Flag && s.value.empty()) s.value = "on";
        std::string why = checkKnobValue(*k, s.value);
        if (!why.empty()) return error = "--set " + v + ": --" + s.name + " " + why, false;
        o_.sets.push_back(s);
        return true;
    }

    const Knob* knob(const std::string& name) const {
        for (const Knob& k : knobs_)
            if (k.name == name) return &k;
        return nullptr;
    }

    // --name [value] of one of the lesson's knobs.
    bool knobFlag(Arg& a, std::string& error) {
        const Knob* k = a.name.size() > 2 ? knob(a.name.substr(2)) : nullptr;
        if (!k) return error = "unknown flag '" + a.name + "'", false;
        if (k->kind == Knob::Kind::Flag) {
            if (!noValue(a, error)) return false;
            a.value = "on";
        } else if (!value(a, error)) {
            return false;
        }
        std::string why = checkKnobValue(*k, a.value);
        if (!why.empty()) return error = a.name + " " + why, false;
        // A repeatable knob given again adds its value to the earlier ones (`--pick 1,2 --pick 3,4`).
        bool again = k->repeatable && !given_.insert(k->name).second;
        o_.knobs[k->name] = again ? o_.knobs[k->name] + ";" + a.value : a.value;
        return true;
    }

    bool crossChecks(std::string& error) const {
        if (o_.gpu && o_.software) return error = "--gpu and --software exclude each other", false;
        int frames = o_.frames > 0 ? o_.frames : kBenchmarkFrames;
        if (o_.benchmark && o_.warmup >= frames)
            return error = "--warmup " + std::to_string(o_.warmup) + " leaves none of the " + std::to_string(frames) +
                           " frames to time",
                   false;
        if (o_.gpu && o_.backend == Backend::OSMesa)
            return error = "--gpu needs --backend egl or window (OSMesa always renders in software)", false;
        return true;
    }

    const std::vector<std::string>& args_;
    const std::vector<Knob>& knobs_;
    Options& o_;
    size_t i_ = 0;
    std::set<std::string> given_;  // the repeatable knobs seen so far
};

}  // namespace

// s as a JSON string, quotes included.
std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

ParseResult parseArgs(const std::vector<std::string>& args, const std::vector<Knob>& knobs, bool haveDisplay) {
    ParseResult r;
    r.options.backend = haveDisplay ? Backend::Window : Backend::Egl;
#ifdef __EMSCRIPTEN__
    r.options.backend = Backend::Web;
#endif
    for (const Knob& k : knobs) r.options.knobs[k.name] = k.defaultValue;
    Parser parser(args, knobs, r.options);
    r.ok = parser.run(r.error);
    return r;
}

// ---------------------------------------------------------------------------------------------
// --help.

static std::string knobUsage(const Knob& k, std::string& flag) {
    switch (k.kind) {
        case Knob::Kind::Flag: flag = "--" + k.name; return k.help;
        case Knob::Kind::Choice:
            flag = "--" + k.name + " " + choiceList(k);
            return k.help + " (default " + k.defaultValue + ")";
        case Knob::Kind::Number:
            flag = "--" + k.name + (k.whole ? " N" : " X");
            return k.help + " (" + formatNumber(k.min) + " to " + formatNumber(k.max) + ", default " + k.defaultValue + ")";
        case Knob::Kind::Vec3: flag = "--" + k.name + " X,Y,Z"; return k.help + " (default " + k.defaultValue + ")";
        case Knob::Kind::Text: flag = "--" + k.name + " V"; return k.help + " (default " + k.defaultValue + ")";
    }
    return k.help;
}

std::string usage(const std::string& program, const std::string& title, const std::vector<Knob>& knobs) {
    std::ostringstream s;
    s << title << "\n\nusage: " << program << " [flags]\n\n";
    auto line = [&](const std::string& flag, const std::string& help) {
        s << "  " << flag;
        for (size_t n = flag.size(); n < 30; ++n) s << ' ';
        s << ' ' << help << '\n';
    };
    if (!knobs.empty()) {
        s << "lesson flags (each can change while the lesson runs: --set, or the overlay):\n";
        for (const Knob& k : knobs) {
            std::string flag;
            std::string help = knobUsage(k, flag);
            line(flag, help);
        }
        s << '\n';
    }
    s << "common flags:\n";
#ifdef __EMSCRIPTEN__
    line("--backend web", "the web build renders into its page's canvas");
#else
    line("--backend window|egl|osmesa", "how to render (default: window with a display, else egl)");
#endif
    line("--gpu", "require a hardware GPU (egl, window)");
    line("--software", "force Mesa's llvmpipe");
    line("--size WxH", "framebuffer size (default 1024x768)");
    line("--frames N", "stop after N frames (headless default 1)");
    line("--dt S", "simulated seconds per frame (default 1/60; headless time is frame x dt)");
    line("--msaa N", "samples per pixel (default 4 in a window, 0 headless)");
    line("--vsync on|off", "window: wait for the display at each swap (default on, off with --benchmark)");
    line("--ui on|off", "the overlay: title, frame times, passes, knobs (default on in a window; F1)");
    line("--set NAME=VALUE@FRAME", "change a lesson flag at the start of that frame, as the overlay does");
    line("--screenshot F.png", "write the last frame as PNG (F12 in a window too)");
    line("--assets DIR", "load the lesson's files from DIR first");
    line("--seed N", "seed of every random number (default 1)");
    line("--benchmark", "time the frames, print one JSON line (default 330 frames)");
    line("--warmup W", "frames not timed by --benchmark (default 30)");
    line("--stats", "print the passes of each frame with their CPU/GPU times");
    line("--verbose", "print context and renderer details");
    line("--list-knobs", "print the lesson flags, one a line: name, kind, default, values (tab-separated)");
    line("--help-markdown", "the lesson flags as a Markdown table (its page's, scripts/update-pages.sh)");
    line("--help", "this text");
    return s.str();
}

std::string knobList(const std::vector<Knob>& knobs) {
    static const char* const kinds[] = {"flag", "choice", "number", "text", "vec3"};
    std::string s;
    for (const Knob& k : knobs) {
        std::string values;
        switch (k.kind) {
            case Knob::Kind::Flag: values = "on|off"; break;
            case Knob::Kind::Choice: values = choiceList(k); break;
            case Knob::Kind::Number:
                values = formatNumber(k.min) + ".." + formatNumber(k.max) + (k.whole ? " whole" : "");
                break;
            case Knob::Kind::Vec3:
                if (k.min < k.max) values = formatNumber(k.min) + ".." + formatNumber(k.max);
                break;
            case Knob::Kind::Text:
                for (const std::string& e : k.examples) values += (values.empty() ? "" : "|") + e;
                break;
        }
        s += k.name + "\t" + kinds[int(k.kind)] + "\t" + k.defaultValue + "\t" + values + "\n";
    }
    return s;
}

// Table cells: '|' would end the cell; in text, '<' would start an HTML tag and '*' emphasis.
// In a code span only '|' needs its backslash (GFM drops it there; the others would show).
static std::string markdownCode(const std::string& code) {
    std::string s;
    for (char c : code) s += c == '|' ? std::string("\\|") : std::string(1, c);
    return "`" + s + "`";
}

static std::string markdownText(const std::string& text) {
    std::string s;
    for (char c : text) {
        if (c == '|') s += "\\|";
        else if (c == '*') s += "\\*";
        else if (c == '<') s += "&lt;";
        else s += c;
    }
    return s;
}

std::string knobMarkdown(const std::vector<Knob>& knobs) {
    std::string s = "| flag | values | default | what it does |\n|---|---|---|---|\n";
    for (const Knob& k : knobs) {
        std::string values;
        switch (k.kind) {
            case Knob::Kind::Flag: values = "flag: on, off"; break;
            case Knob::Kind::Choice:
                for (const std::string& c : k.choices) values += (values.empty() ? "" : " \\| ") + markdownCode(c);
                break;
            case Knob::Kind::Number:
                values = formatNumber(k.min) + " to " + formatNumber(k.max) + (k.whole ? ", whole" : "");
                break;
            case Knob::Kind::Vec3:
                values = "x,y,z";
                if (k.min < k.max) values += ", each " + formatNumber(k.min) + " to " + formatNumber(k.max);
                break;
            case Knob::Kind::Text:
                values = "text";
                for (size_t i = 0; i < k.examples.size(); ++i)
                    values += (i == 0 ? ", e.g. " : ", ") + markdownCode(k.examples[i]);
                break;
        }
        std::string def = k.defaultValue.empty() ? "(none)" : markdownCode(k.defaultValue);
        s += "| `--" + k.name + "` | " + values + " | " + def + " | " + markdownText(k.help) + " |\n";
    }
    return s;
}

std::vector<KnobListing> parseKnobList(const std::string& text) {
    std::vector<KnobListing> list;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::vector<std::string> f;
        size_t start = 0;
        for (size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
            f.push_back(line.substr(start, tab - start));
        f.push_back(line.substr(start));
        if (f.size() == 4) list.push_back({f[0], f[1], f[2], f[3]});
    }
    return list;
}

}  // namespace ogl
