// Where a lesson's files are found: --assets DIR, then beside the executable, then the
// lesson's source folder (OGL_TUTORIALS_SOURCE overrides where that folder is, for a moved tree).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace ogl {

// Set once by the App; tests may call it directly.
void setResourceDirs(std::vector<std::string> dirs);
const std::vector<std::string>& resourceDirs();

// The folders a lesson searches, in order, for the given --assets value and source folder.
std::vector<std::string> lessonResourceDirs(const std::string& assetsDir, const std::string& lessonSourceDir);

// Full path of an existing file, or "" with `tried` listing every path looked at.
// Absolute names are used as they are.
std::string findResource(const std::string& name, std::vector<std::string>* tried = nullptr);

// findResource, printing "name: not found (tried a, b, c)" on failure.
std::string findResourceOrComplain(const std::string& name);

// Reads a whole file; false with a one-line reason in `error` on failure.
bool readFile(const std::string& path, std::string& out, std::string& error);

// A whole file mapped read-only (no copy: a 50 MB OBJ is parsed straight from the page cache).
class MappedFile {
public:
    MappedFile() = default;
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    // False with a one-line reason naming the file.
    bool open(const std::string& path, std::string& error);
    std::string_view view() const { return {static_cast<const char*>(data_), size_}; }

private:
    void* data_ = nullptr;
    size_t size_ = 0;
};

std::string executableDir();

}  // namespace ogl
