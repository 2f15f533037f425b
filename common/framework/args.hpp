// Command line of every lesson: the shared flags (DESIGN §4) and each lesson's own knobs.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ogl {

// Web: the page's canvas, in the web build only (its one backend).
enum class Backend { Window, Egl, OSMesa, Web };
const char* backendName(Backend b);

// A lesson's own setting: `--name value` (or `--name` alone for a Flag) on the command line,
// `--set name=value@frame` while it runs, or a widget of the overlay. The declaration says all
// of it: kind, default, help, and the values allowed.
struct Knob {
    enum class Kind { Flag, Choice, Number, Text, Vec3 };
    Kind kind = Kind::Flag;
    std::string name;
    std::string defaultValue;
    std::string help;
    std::vector<std::string> choices;  // Choice: the allowed values
    double min = 0, max = 0;           // Number: inclusive range; Vec3: each component's, when min < max
    bool whole = false;                // Number: whole numbers only
    std::function<bool(const std::string&)> valid;  // Text: checked while parsing, when set
    std::vector<std::string> examples;              // Text: a few values it takes (--list-knobs, knob walks)
    bool repeatable = false;  // Text: given again on the command line, its values join with ';'

    static Knob flag(std::string name, std::string help);  // "on" or "off" (default off)
    static Knob choice(std::string name, std::string def, std::string help, std::vector<std::string> choices);
    static Knob number(std::string name, double def, std::string help, double min, double max);
    static Knob integer(std::string name, long long def, std::string help, long long min, long long max);
    // Free text (e.g. a file name); `valid`, when given, rejects malformed values.
    static Knob text(std::string name, std::string def, std::string help,
                     std::function<bool(const std::string&)> valid = nullptr, std::vector<std::string> examples = {});
    // Three numbers "x,y,z" (a position, a colour, angles), each within [min, max] when min < max.
    static Knob vec3(std::string name, std::string def, std::string help, double min = 0, double max = 0);
};

// Empty when `value` is allowed for the knob, else why not ("expects a number from 0 to 10").
std::string checkKnobValue(const Knob& knob, const std::string& value);

// s as a JSON string, quotes and escapes included (the --benchmark line, the web page).
std::string jsonString(const std::string& s);

constexpr int kBenchmarkFrames = 330;  // --benchmark without --frames

// --set NAME=VALUE@FRAME: the knob takes the value at the start of that frame.
struct ScheduledSet {
    std::string name, value;
    int frame = 0;
};

struct Options {
    Backend backend = Backend::Egl;
    bool gpu = false, software = false;
    int width = 1024, height = 768;
    int frames = 0;          // 0: the default (1 headless, until closed in a window)
    double dt = 1.0 / 60.0;  // simulated seconds per frame
    bool dtGiven = false;
    int msaa = -1;           // -1: the default (4 in a window, 0 headless)
    int vsync = -1;          // window swap interval: -1 the default (on, off for --benchmark), 0 off, 1 on
    int ui = -1;             // the overlay: -1 the default (shown in a window, hidden headless), 0 off, 1 on
    std::string screenshot;
    std::string assets;
    uint32_t seed = 1;
    bool help = false, verbose = false, listKnobs = false, helpMarkdown = false;
    bool benchmark = false, stats = false;
    int warmup = 30;  // --benchmark: frames not timed
    std::map<std::string, std::string> knobs;  // every knob, with its default when not given
    std::vector<ScheduledSet> sets;             // in the order given
};

struct ParseResult {
    bool ok = false;
    Options options;
    std::string error;  // one line, when !ok
};

// args excludes the program name. haveDisplay picks the default backend.
ParseResult parseArgs(const std::vector<std::string>& args, const std::vector<Knob>& knobs, bool haveDisplay);
std::string usage(const std::string& program, const std::string& title, const std::vector<Knob>& knobs);
// --list-knobs: a knob a line, "name<TAB>kind<TAB>default<TAB>values", values being a Flag's
// "on|off", a Choice's "a|b|c", a Number's "min..max" (with " whole" for integers), a Vec3's
// "min..max" or "", a Text's examples "a|b". For tools that walk or document the knobs.
std::string knobList(const std::vector<Knob>& knobs);
// --help-markdown: the knobs as a Markdown table (flag, values, default, what it does), the
// table scripts/update-pages.sh writes into the lesson's page (README.md in its folder).
std::string knobMarkdown(const std::vector<Knob>& knobs);
// Reads knobList's text back: one entry a well-formed line, in order.
struct KnobListing {
    std::string name, kind, defaultValue, values;
};
std::vector<KnobListing> parseKnobList(const std::string& text);

// Helpers the lessons' knobs use too.
bool parseNumber(const std::string& s, double& out);
bool parseInt(const std::string& s, long long& out);
// "1,2.5,-3" -> {1, 2.5, -3}; false on anything else or on a count other than expectCount (when > 0).
bool parseNumberList(const std::string& s, std::vector<double>& out, size_t expectCount = 0);
std::string formatNumber(double v);

}  // namespace ogl
