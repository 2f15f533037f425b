#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/framework/resources.hpp"

namespace fs = std::filesystem;

namespace {
struct TempDirs : ::testing::Test {
    fs::path root;
    void SetUp() override {
        root = fs::temp_directory_path() / ("ogl_resources_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(root / "a");
        fs::create_directories(root / "b");
    }
    void TearDown() override {
        fs::remove_all(root);
        ogl::setResourceDirs({});
    }
    void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
};
}  // namespace

TEST_F(TempDirs, FindsTheFirstFolderThatHasTheFile) {
    write(root / "a" / "x.txt", "a");
    write(root / "b" / "x.txt", "b");
    write(root / "b" / "y.txt", "b");
    ogl::setResourceDirs({(root / "a").string(), (root / "b").string()});
    EXPECT_EQ(ogl::findResource("x.txt"), (root / "a" / "x.txt").string());
    EXPECT_EQ(ogl::findResource("y.txt"), (root / "b" / "y.txt").string());
}

TEST_F(TempDirs, MissingFileListsEveryPathTried) {
    ogl::setResourceDirs({(root / "a").string(), (root / "b").string()});
    std::vector<std::string> tried;
    EXPECT_EQ(ogl::findResource("nope.obj", &tried), "");
    ASSERT_EQ(tried.size(), 2u);
    EXPECT_EQ(tried[0], (root / "a" / "nope.obj").string());
    EXPECT_EQ(tried[1], (root / "b" / "nope.obj").string());
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(ogl::findResourceOrComplain("nope.obj"), "");
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("nope.obj: not found (tried " + tried[0] + ", " + tried[1] + ")"), std::string::npos) << err;
}

TEST_F(TempDirs, FoldersAreNotFiles) {
    fs::create_directories(root / "a" / "dir.obj");
    ogl::setResourceDirs({(root / "a").string()});
    EXPECT_EQ(ogl::findResource("dir.obj"), "");
}

TEST_F(TempDirs, AbsolutePathsAreUsedAsTheyAre) {
    write(root / "b" / "z.txt", "z");
    ogl::setResourceDirs({(root / "a").string()});
    EXPECT_EQ(ogl::findResource((root / "b" / "z.txt").string()), (root / "b" / "z.txt").string());
    EXPECT_EQ(ogl::findResource((root / "a" / "z.txt").string()), "");
}

TEST_F(TempDirs, LessonSearchesAssetsThenExecutableThenSource) {
    unsetenv("OGL_TUTORIALS_SOURCE");
    auto dirs = ogl::lessonResourceDirs("/my/assets", "/src/tutorial02_red_triangle");
    ASSERT_EQ(dirs.size(), 3u);
    EXPECT_EQ(dirs[0], "/my/assets");
    EXPECT_EQ(dirs[1], ogl::executableDir());
    EXPECT_EQ(dirs[2], "/src/tutorial02_red_triangle");
    EXPECT_EQ(ogl::lessonResourceDirs("", "").size(), 1u);
}

TEST_F(TempDirs, MovedSourceTreeIsFoundThroughTheEnvironment) {
    setenv("OGL_TUTORIALS_SOURCE", "/elsewhere", 1);
    auto dirs = ogl::lessonResourceDirs("", "/src/tutorial02_red_triangle");
    unsetenv("OGL_TUTORIALS_SOURCE");
    EXPECT_EQ(dirs.back(), "/elsewhere/tutorial02_red_triangle");
}

TEST_F(TempDirs, ReadFileReadsBytesAndReportsMissingFiles) {
    write(root / "a" / "bin", std::string("x\0y\r\n", 5));
    std::string out, error;
    ASSERT_TRUE(ogl::readFile((root / "a" / "bin").string(), out, error));
    EXPECT_EQ(out, std::string("x\0y\r\n", 5));
    EXPECT_FALSE(ogl::readFile((root / "a" / "none").string(), out, error));
    EXPECT_NE(error.find("none: cannot open"), std::string::npos) << error;
}
