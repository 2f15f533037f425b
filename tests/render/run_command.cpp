#include "run_command.hpp"

#include <cstdio>
#include <sys/wait.h>

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

LessonRun runCommand(const std::string& command, int timeoutSeconds) {
    LessonRun run;
    std::string full = "LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe timeout " + std::to_string(timeoutSeconds) +
                       " sh -c " + shellQuote(command) + " 2>&1";
    FILE* pipe = popen(full.c_str(), "r");
    if (!pipe) return run;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) run.output.append(buf, n);
    int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}
