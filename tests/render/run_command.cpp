#include "run_command.hpp"

#include <cstdio>
#include <sys/wait.h>

LessonRun runCommand(const std::string& command, int timeoutSeconds) {
    LessonRun run;
    std::string quoted;  // the command as one single-quoted word for sh -c, its own quotes kept
    for (char c : command) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    std::string full = "LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe timeout " + std::to_string(timeoutSeconds) +
                       " sh -c '" + quoted + "' 2>&1";
    FILE* pipe = popen(full.c_str(), "r");
    if (!pipe) return run;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) run.output.append(buf, n);
    int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}
