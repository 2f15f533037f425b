#include "resources.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ogl {

static std::vector<std::string> g_dirs;

void setResourceDirs(std::vector<std::string> dirs) { g_dirs = std::move(dirs); }
const std::vector<std::string>& resourceDirs() { return g_dirs; }

std::string executableDir() {
    char buf[4096];
    ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
    if (n <= 0) return "";
    std::string path(buf, size_t(n));
    size_t slash = path.rfind('/');
    return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::vector<std::string> lessonResourceDirs(const std::string& assetsDir, const std::string& lessonSourceDir) {
    std::vector<std::string> dirs;
    if (!assetsDir.empty()) dirs.push_back(assetsDir);
    std::string exe = executableDir();
    if (!exe.empty()) dirs.push_back(exe);
    std::string source = lessonSourceDir;
    // A moved source tree: OGL_TUTORIALS_SOURCE names its root, the lesson keeps its folder name.
    if (const char* root = std::getenv("OGL_TUTORIALS_SOURCE"); root && !source.empty()) {
        size_t slash = source.rfind('/');
        source = std::string(root) + "/" + (slash == std::string::npos ? source : source.substr(slash + 1));
    }
    if (!source.empty() && source != exe) dirs.push_back(source);
    return dirs;
}

static bool isFile(const std::string& p) {
    struct stat st;
    return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string findResource(const std::string& name, std::vector<std::string>* tried) {
    if (tried) tried->clear();
    if (name.empty()) return "";
    if (name[0] == '/') {
        if (tried) tried->push_back(name);
        return isFile(name) ? name : "";
    }
    for (const std::string& dir : g_dirs) {
        std::string p = dir + "/" + name;
        if (tried) tried->push_back(p);
        if (isFile(p)) return p;
    }
    if (g_dirs.empty()) {  // no lesson set up the search: the working directory, as the text does
        if (tried) tried->push_back(name);
        if (isFile(name)) return name;
    }
    return "";
}

std::string findResourceOrComplain(const std::string& name) {
    std::vector<std::string> tried;
    std::string p = findResource(name, &tried);
    if (p.empty()) {
        std::string list;
        for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
        std::fprintf(stderr, "%s: not found (tried %s)\n", name.c_str(), list.c_str());
    }
    return p;
}

bool readFile(const std::string& path, std::string& out, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = path + ": cannot open (" + std::strerror(errno) + ")";
        return false;
    }
    in.seekg(0, std::ios::end);
    std::streamoff size = in.tellg();
    if (size < 0) {
        error = path + ": cannot read";
        return false;
    }
    in.seekg(0, std::ios::beg);
    out.assign(size_t(size), '\0');
    if (size > 0 && !in.read(&out[0], size)) {
        error = path + ": read error";
        return false;
    }
    return true;
}

MappedFile::~MappedFile() {
    if (data_) munmap(data_, size_);
}

bool MappedFile::open(const std::string& path, std::string& error) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = path + ": cannot open (" + std::strerror(errno) + ")";
        return false;
    }
    struct stat st;
    bool ok = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    if (ok && st.st_size > 0) {
        void* p = mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
        ok = p != MAP_FAILED;
        if (ok) {
            data_ = p;
            size_ = size_t(st.st_size);
        }
    }
    ::close(fd);
    if (!ok) error = path + ": cannot read";
    return ok;
}

}  // namespace ogl
