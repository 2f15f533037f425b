// Tutorial 05: a textured cube. The lesson-4 cube with UV coordinates instead of colours,
// its texture loaded from BMP, TGA or DDS, and the filtering modes the text compares.
#include <GL/glew.h>

#include <cstdio>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/framework/cube.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 05 - Textured Cube",
                 {ogl::Knob::choice("format", "bmp", "which uvtemplate file to load (the text starts with the BMP)",
                                    {"bmp", "tga", "dds"}),
                  ogl::textureFilterKnob(),
                  // The text's three exercises, on the DDS (--format dds).
                  ogl::Knob::choice("dds-flip", "loader",
                                    "the exercise: where V is flipped for DDS: in the loader, nowhere (upside down), "
                                    "in the shader",
                                    {"loader", "off", "shader"}),
                  ogl::Knob::choice("dds-format", "dxt1", "the exercise: uvtemplate.DDS as DXT1, DXT3, DXT5 or uncompressed",
                                    {"dxt1", "dxt3", "dxt5", "none"}),
                  ogl::Knob::choice("mipmaps", "file",
                                    "the exercise: the file's mipmaps, or a file exported without them (none: black) "
                                    "and three fixes",
                                    {"file", "none", "generate", "no-mip-filter", "max-level"})});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    // Enable depth test: accept a fragment if it is closer to the camera than the former one.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("TransformVertexShader.vertexshader", "TextureFragmentShader.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");
    GLuint FlipVID = glGetUniformLocation(programID, "flipV");

    glm::mat4 View = glm::lookAt(glm::vec3(4, 3, 3), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    glm::mat4 Model = glm::mat4(1.0f);

    GLuint Texture = 0;  // loaded in the loop: --format can change while the lesson runs
    GLuint TextureID = glGetUniformLocation(programID, "myTextureSampler");

    // The lesson-4 cube and two UV coordinates for each of its vertices (common/framework/cube.hpp: the
    // whole uvtemplate on every face, upright seen from outside, as assetgen's cube.obj).
    using ogl::cube::g_vertex_buffer_data;
    using ogl::cube::g_uv_buffer_data;

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);

    GLuint uvbuffer;
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_uv_buffer_data), g_uv_buffer_data, GL_STATIC_DRAW);

    while (app.frame()) {
        // Load the texture (again when --format changes). All three loaders give OpenGL's row
        // order (the picture's bottom row at v = 0), so the same UVs fit every format; the text
        // instead flips V for DDS.
        const std::string& format = app.knob("format");
        const std::string &ddsFlip = app.knob("dds-flip"), &mipmaps = app.knob("mipmaps");
        const bool dds = format == "dds";
        if (app.changed({"format", "dds-flip", "dds-format", "mipmaps"})) {
            glDeleteTextures(1, &Texture);
            if (!dds) {
                Texture = format == "bmp" ? loadBMP_custom("uvtemplate.bmp") : loadTGA_glfw("uvtemplate.tga");
            } else {
                // The exercises: the DDS in another format or exported without mipmaps, loaded with
                // the flip where --dds-flip puts it. The default flips in the loader: one place, and
                // then the DDS needs the same UVs as the BMP and the TGA (and every model's UVs stay
                // as exported); the shader's 1-v would have to go with every DDS the program draws.
                const std::string& ddsFormat = app.knob("dds-format");
                std::string file = ddsFormat == "dxt1" ? "uvtemplate" : "uvtemplate_" + (ddsFormat == "none" ? std::string("rgba") : ddsFormat);
                file += mipmaps == "file" ? ".DDS" : "_nomips.DDS";
                ogl::DdsLoadOptions options;
                options.flipRows = ddsFlip == "loader";
                options.limitLevels = mipmaps == "file";  // the text's loader, for the file without mipmaps
                std::string summary;
                options.summary = &summary;
                Texture = ogl::loadDDS(file.c_str(), options);
                if (Texture) std::printf("%s\n", summary.c_str());
                if (Texture && mipmaps == "generate") {  // fix 1: make the missing levels
                    glBindTexture(GL_TEXTURE_2D, Texture);
                    glGenerateMipmap(GL_TEXTURE_2D);
                } else if (Texture && mipmaps == "max-level") {  // fix 3: say there is only level 0
                    glBindTexture(GL_TEXTURE_2D, Texture);
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
                }
            }
            if (!Texture) {
                app.fail("cannot load the texture");
                break;
            }
        }
        // The filtering the lesson compares (common/texture: nearest is the text's first
        // loadBMP_custom, blocky; linear blends the 4 nearest texels; trilinear adds mipmaps).
        if (app.changed({"format", "dds-flip", "dds-format", "mipmaps", "texture-filter"})) {
            if (!ogl::setTextureFilter(app, Texture)) break;
            if (dds && mipmaps == "no-mip-filter") {  // fix 2: a minification filter that reads no mip level
                glBindTexture(GL_TEXTURE_2D, Texture);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            }
        }
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        // The projection follows the framebuffer's aspect, each frame: a window may be resized.
        glm::mat4 Projection =
            glm::perspective(glm::radians(45.0f), float(app.width()) / float(app.height()), 0.1f, 100.0f);
        glm::mat4 MVP = Projection * View * Model;

        glUseProgram(programID);
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
        glUniform1i(FlipVID, dds && ddsFlip == "shader");

        // Bind our texture in Texture Unit 0, and set our "myTextureSampler" sampler to use it.
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);

        // 1rst attribute buffer : vertices
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);

        // 2nd attribute buffer : UVs (size 2: U+V)
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);

        glDrawArrays(GL_TRIANGLES, 0, 12 * 3);  // 12*3 indices starting at 0 -> 12 triangles

        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteProgram(programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
