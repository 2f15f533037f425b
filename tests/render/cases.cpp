#include "cases.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "common/framework/args.hpp"
#include "run_command.hpp"

// The lesson's --list-knobs, kept in the build folder until the lesson is rebuilt: every test
// process reads the cases as it starts (to name its tests), and asking the 20 lessons each time
// took 1.6 s a process, some 700 processes a test run.
static std::string listKnobs(const std::string& buildDir, const std::string& lesson) {
    namespace fs = std::filesystem;
    const fs::path exe = fs::path(buildDir) / lesson / lesson;
    const fs::path kept = fs::path(buildDir) / "tests" / "knob-lists" / (lesson + ".txt");
    std::error_code error;
    const auto built = fs::last_write_time(exe, error);
    if (!error && fs::exists(kept) && fs::last_write_time(kept, error) >= built && !error) {
        std::ifstream in(kept);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    LessonRun run = runCommand(exe.string() + " --list-knobs");
    if (run.exitCode == 0) {  // written whole, then renamed: processes started together may race
        fs::create_directories(kept.parent_path(), error);
        const fs::path part = kept.string() + "." + std::to_string(::getpid());
        std::ofstream(part) << run.output;
        fs::rename(part, kept, error);
    }
    return run.output;
}

// "--name default" for each knob of the lesson (its --list-knobs).
static const std::set<std::string>& knobDefaults(const std::string& buildDir, const std::string& lesson) {
    static std::map<std::string, std::set<std::string>> cache;
    auto [it, fresh] = cache.try_emplace(lesson);
    if (!fresh) return it->second;
    for (const ogl::KnobListing& k : ogl::parseKnobList(listKnobs(buildDir, lesson)))
        it->second.insert(k.kind == "flag" ? "--" + k.name + (k.defaultValue == "on" ? "" : " off")
                                           : "--" + k.name + " " + k.defaultValue);
    return it->second;
}

std::vector<GoldenCase> readCases(const std::string& sourceDir, const std::string& buildDir) {
    std::vector<GoldenCase> cases;
    std::ifstream in(sourceDir + "/tests/render/cases.txt");
    std::string line;
    std::map<std::string, std::string> sameAsBase;
    while (std::getline(in, line)) {
        const std::string marker = "# same-as-base ";
        if (line.rfind(marker, 0) == 0) {
            size_t colon = line.find(':');
            sameAsBase[line.substr(marker.size(), colon - marker.size())] = line.substr(colon + 2);
        }
        if (line.empty() || line[0] == '#') continue;
        // cases.txt quotes only one value ("Hello, world! àéç"): split on spaces outside quotes.
        std::vector<std::string> words;
        std::string word;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ' ' && !quoted) {
                if (!word.empty()) words.push_back(word);
                word.clear();
            } else word += c;
        }
        if (!word.empty()) words.push_back(word);
        GoldenCase c{words[0], words[1], {words.begin() + 2, words.end()}, {}, sameAsBase[words[0]]};
        const std::set<std::string>& defaults = knobDefaults(buildDir, c.lesson);
        for (size_t i = 0; i < c.flags.size(); ++i) {
            bool hasValue = i + 1 < c.flags.size() && c.flags[i + 1].rfind("--", 0) != 0;
            std::string pair = hasValue ? c.flags[i] + " " + c.flags[i + 1] : c.flags[i];
            if (!defaults.count(pair)) c.pairs.insert(pair);  // a knob set to its default changes nothing
            if (hasValue) ++i;
        }
        cases.push_back(c);
    }
    return cases;
}

bool isPose(const std::string& pair) {
    for (const char* f : {"--camera ", "--frames ", "--dt "})
        if (pair.rfind(f, 0) == 0) return true;
    return false;
}

const GoldenCase* findBase(const std::vector<GoldenCase>& cases, const GoldenCase& c) {
    const GoldenCase* base = nullptr;
    for (const GoldenCase& other : cases) {
        if (other.lesson != c.lesson || other.pairs.size() >= c.pairs.size()) continue;
        if (!std::includes(c.pairs.begin(), c.pairs.end(), other.pairs.begin(), other.pairs.end())) continue;
        if (!base || other.pairs.size() > base->pairs.size()) base = &other;
    }
    return base;
}
