#include "args.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace ogl {

const char* backendName(Backend b) {
    switch (b) {
        case Backend::Window: return "window";
        case Backend::Egl: return "egl";
        case Backend::OSMesa: return "osmesa";
    }
    return "?";
}

Knob Knob::flag(std::string name, std::string help) {
    Knob k;
    k.kind = Kind::Flag;
    k.name = std::move(name);
    k.defaultValue = "off";
    k.help = std::move(help);
    return k;
}

Knob Knob::choice(std::string name, std::string def, std::string help, std::vector<std::string> choices) {
    Knob k;
    k.kind = Kind::Choice;
    k.name = std::move(name);
    k.defaultValue = std::move(def);
    k.help = std::move(help);
    k.choices = std::move(choices);
    return k;
}

static std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

Knob Knob::number(std::string name, double def, std::string help, double min, double max) {
    Knob k;
    k.kind = Kind::Number;
    k.name = std::move(name);
    k.defaultValue = formatNumber(def);
    k.help = std::move(help);
    k.min = min;
    k.max = max;
    return k;
}

Knob Knob::text(std::string name, std::string def, std::string help, std::function<bool(const std::string&)> valid) {
    Knob k;
    k.valid = std::move(valid);
    k.kind = Kind::Text;
    k.name = std::move(name);
    k.defaultValue = std::move(def);
    k.help = std::move(help);
    return k;
}

Knob Knob::vec3(std::string name, std::string def, std::string help) {
    return text(std::move(name), std::move(def), std::move(help) + ", as x,y,z", [](const std::string& v) {
        std::vector<double> xyz;
        return parseNumberList(v, xyz, 3);
    });
}

bool parseNumber(const std::string& s, double& out) {
    if (s.empty()) return false;
    const char* first = s.data();
    if (*first == '+') ++first;  // from_chars takes no '+'
    auto [end, ec] = std::from_chars(first, s.data() + s.size(), out);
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

namespace {

struct Parser {
    const std::vector<std::string>& args;
    size_t i = 0;
    std::string error;

    // The value of the flag at args[i]: "--x=v" or "--x v".
    bool value(const std::string& flag, const std::string& inlineValue, bool hasInline, std::string& out) {
        if (hasInline) {
            out = inlineValue;
            return true;
        }
        if (i + 1 >= args.size()) {
            error = flag + " needs a value";
            return false;
        }
        out = args[++i];
        return true;
    }
};

bool intInRange(const std::string& flag, const std::string& v, long long lo, long long hi, long long& out,
                std::string& error) {
    if (!parseInt(v, out) || out < lo || out > hi) {
        error = flag + " expects a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                ", got '" + v + "'";
        return false;
    }
    return true;
}

}  // namespace

ParseResult parseArgs(const std::vector<std::string>& args, const std::vector<Knob>& knobs, bool haveDisplay) {
    ParseResult r;
    Options& o = r.options;
    o.backend = haveDisplay ? Backend::Window : Backend::Egl;
    for (const Knob& k : knobs) o.knobs[k.name] = k.defaultValue;

    Parser p{args, 0, {}};
    std::string& error = p.error;
    for (; p.i < args.size(); ++p.i) {
        std::string arg = args[p.i];
        if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
            r.error = "unexpected argument '" + arg + "'";
            return r;
        }
        std::string inlineValue;
        bool hasInline = false;
        size_t eq = arg.find('=');
        if (eq != std::string::npos) {
            inlineValue = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
            hasInline = true;
        }
        auto noValue = [&]() {
            if (hasInline) error = arg + " takes no value";
            return !hasInline;
        };
        std::string v;
        long long n = 0;
        bool ok = true;
        if (arg == "--help") {
            ok = noValue();
            o.help = true;
        } else if (arg == "--verbose") {
            ok = noValue();
            o.verbose = true;
        } else if (arg == "--benchmark") {
            ok = noValue();
            o.benchmark = true;
        } else if (arg == "--stats") {
            ok = noValue();
            o.stats = true;
        } else if (arg == "--warmup") {
            ok = p.value(arg, inlineValue, hasInline, v) && intInRange(arg, v, 0, 100000000, n, error);
            if (ok) o.warmup = int(n);
        } else if (arg == "--gpu") {
            ok = noValue();
            o.gpu = true;
        } else if (arg == "--software") {
            ok = noValue();
            o.software = true;
        } else if (arg == "--backend") {
            ok = p.value(arg, inlineValue, hasInline, v);
            if (ok) {
                if (v == "window") o.backend = Backend::Window;
                else if (v == "egl") o.backend = Backend::Egl;
                else if (v == "osmesa") o.backend = Backend::OSMesa;
                else {
                    error = "--backend expects window, egl or osmesa, got '" + v + "'";
                    ok = false;
                }
            }
        } else if (arg == "--size") {
            ok = p.value(arg, inlineValue, hasInline, v);
            if (ok) {
                size_t x = v.find('x');
                long long w = 0, h = 0;
                if (x == std::string::npos || !parseInt(v.substr(0, x), w) || !parseInt(v.substr(x + 1), h) ||
                    w < 1 || h < 1 || w > 16384 || h > 16384) {
                    error = "--size expects WxH with each side from 1 to 16384, got '" + v + "'";
                    ok = false;
                } else {
                    o.width = int(w);
                    o.height = int(h);
                }
            }
        } else if (arg == "--frames") {
            ok = p.value(arg, inlineValue, hasInline, v) && intInRange(arg, v, 1, 100000000, n, error);
            if (ok) o.frames = int(n);
        } else if (arg == "--dt") {
            ok = p.value(arg, inlineValue, hasInline, v);
            double d;
            if (ok && (!parseNumber(v, d) || d < 0 || d > 3600)) {
                error = "--dt expects seconds from 0 to 3600, got '" + v + "'";
                ok = false;
            } else if (ok) {
                o.dt = d;
                o.dtGiven = true;
            }
        } else if (arg == "--msaa") {
            ok = p.value(arg, inlineValue, hasInline, v) && intInRange(arg, v, 0, 32, n, error);
            if (ok) o.msaa = int(n);
        } else if (arg == "--vsync") {
            ok = p.value(arg, inlineValue, hasInline, v);
            if (ok && v != "on" && v != "off") {
                error = "--vsync expects on or off, got '" + v + "'";
                ok = false;
            }
            if (ok) o.vsync = v == "on" ? 1 : 0;
        } else if (arg == "--screenshot") {
            ok = p.value(arg, inlineValue, hasInline, o.screenshot);
            if (ok && o.screenshot.empty()) {
                error = "--screenshot needs a file name";
                ok = false;
            }
        } else if (arg == "--assets") {
            ok = p.value(arg, inlineValue, hasInline, o.assets);
            if (ok && o.assets.empty()) {
                error = "--assets needs a folder";
                ok = false;
            }
        } else if (arg == "--seed") {
            ok = p.value(arg, inlineValue, hasInline, v) && intInRange(arg, v, 0, 4294967295LL, n, error);
            if (ok) o.seed = uint32_t(n);
        } else {
            const Knob* knob = nullptr;
            for (const Knob& k : knobs)
                if ("--" + k.name == arg) knob = &k;
            if (!knob) {
                r.error = "unknown flag '" + arg + "'";
                return r;
            }
            if (knob->kind == Knob::Kind::Flag) {
                ok = noValue();
                v = "on";
            } else {
                ok = p.value(arg, inlineValue, hasInline, v);
            }
            if (ok && knob->kind == Knob::Kind::Choice) {
                bool found = false;
                std::string list;
                for (const std::string& c : knob->choices) {
                    found |= (c == v);
                    list += (list.empty() ? "" : "|") + c;
                }
                if (!found) {
                    error = arg + " expects " + list + ", got '" + v + "'";
                    ok = false;
                }
            } else if (ok && knob->kind == Knob::Kind::Number) {
                double d;
                if (!parseNumber(v, d) || d < knob->min || d > knob->max) {
                    error = arg + " expects a number from " + formatNumber(knob->min) + " to " +
                            formatNumber(knob->max) + ", got '" + v + "'";
                    ok = false;
                }
            } else if (ok && knob->kind == Knob::Kind::Text && knob->valid && !knob->valid(v)) {
                error = arg + " expects " + knob->help + ", got '" + v + "'";
                ok = false;
            }
            if (ok) o.knobs[knob->name] = v;
        }
        if (!ok) {
            r.error = error;
            return r;
        }
    }
    if (o.gpu && o.software) {
        r.error = "--gpu and --software exclude each other";
        return r;
    }
    if (o.benchmark && o.warmup >= (o.frames > 0 ? o.frames : kBenchmarkFrames)) {
        r.error = "--warmup " + std::to_string(o.warmup) + " leaves none of the " +
                  std::to_string(o.frames > 0 ? o.frames : kBenchmarkFrames) + " frames to time";
        return r;
    }
    if (o.gpu && o.backend == Backend::OSMesa) {
        r.error = "--gpu needs --backend egl or window (OSMesa always renders in software)";
        return r;
    }
    r.ok = true;
    return r;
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
        s << "lesson flags:\n";
        for (const Knob& k : knobs) {
            switch (k.kind) {
                case Knob::Kind::Flag: line("--" + k.name, k.help); break;
                case Knob::Kind::Choice: {
                    std::string list;
                    for (const std::string& c : k.choices) list += (list.empty() ? "" : "|") + c;
                    line("--" + k.name + " " + list, k.help + " (default " + k.defaultValue + ")");
                    break;
                }
                case Knob::Kind::Number:
                    line("--" + k.name + " X", k.help + " (" + formatNumber(k.min) + " to " + formatNumber(k.max) +
                                                   ", default " + k.defaultValue + ")");
                    break;
                case Knob::Kind::Text: line("--" + k.name + " V", k.help + " (default " + k.defaultValue + ")"); break;
            }
        }
        s << '\n';
    }
    s << "common flags:\n";
    line("--backend window|egl|osmesa", "how to render (default: window with a display, else egl)");
    line("--gpu", "require a hardware GPU (egl, window)");
    line("--software", "force Mesa's llvmpipe");
    line("--size WxH", "framebuffer size (default 1024x768)");
    line("--frames N", "stop after N frames (headless default 1)");
    line("--dt S", "simulated seconds per frame (default 1/60; headless time is frame x dt)");
    line("--msaa N", "samples per pixel (default 4 in a window, 0 headless)");
    line("--vsync on|off", "window: wait for the display at each swap (default on, off with --benchmark)");
    line("--screenshot F.png", "write the last frame as PNG (F12 in a window too)");
    line("--assets DIR", "load the lesson's files from DIR first");
    line("--seed N", "seed of every random number (default 1)");
    line("--benchmark", "time the frames, print one JSON line (default 330 frames)");
    line("--warmup W", "frames not timed by --benchmark (default 30)");
    line("--stats", "print the passes of each frame with their CPU/GPU times");
    line("--verbose", "print context and renderer details");
    line("--help", "this text");
    return s.str();
}

}  // namespace ogl
