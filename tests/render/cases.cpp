#include "cases.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "common/framework/args.hpp"
#include "run_command.hpp"

// "--name default" for each knob of the lesson (its --list-knobs).
static const std::set<std::string>& knobDefaults(const std::string& buildDir, const std::string& lesson) {
    static std::map<std::string, std::set<std::string>> cache;
    auto [it, fresh] = cache.try_emplace(lesson);
    if (!fresh) return it->second;
    for (const ogl::KnobListing& k :
         ogl::parseKnobList(runCommand(buildDir + "/" + lesson + "/" + lesson + " --list-knobs").output))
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
