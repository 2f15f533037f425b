// Tutorial 03: matrices. The red triangle at the origin, seen in perspective from (4,3,3).
#include <GL/glew.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/shader.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 03 - Matrices",
                 {ogl::Knob::choice("projection", "perspective", "the exercise: glm::ortho instead of glm::perspective",
                                    {"perspective", "ortho"}),
                  ogl::Knob::choice("model", "identity",
                                    "the model matrix: identity, T*R*S (scale first) or S*R*T (translate first)",
                                    {"identity", "trs", "srt"}),
                  ogl::Knob::flag("upside-down", "camera up vector (0,-1,0)")});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("SimpleTransform.vertexshader", "SingleColor.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");

    // Get a handle for our "MVP" uniform. Only at initialisation time.
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");

    static const GLfloat g_vertex_buffer_data[] = {
        -1.0f, -1.0f, 0.0f,
         1.0f, -1.0f, 0.0f,
         0.0f,  1.0f, 0.0f,
    };

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);

    // The translation, rotation and scaling of the exercise.
    glm::mat4 TranslationMatrix = glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    glm::mat4 RotationMatrix = glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    glm::mat4 ScalingMatrix = glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));

    // The text computes the matrices once, before the loop; here they are made each frame, since
    // the window can be resized and the knobs changed while the lesson runs (--set, the overlay).
    while (app.frame()) {
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        glClear(GL_COLOR_BUFFER_BIT);

        // Modern GLM takes radians (the text's GLM took degrees), and glm::perspective's angle is
        // the vertical field of view (the text's comment says horizontal). The aspect follows the
        // framebuffer (4:3 at the default 1024x768, as in the text).
        float aspect = float(app.width()) / float(app.height());
        glm::mat4 Projection = glm::perspective(glm::radians(45.0f), aspect, 0.1f, 100.0f);
        if (app.knob("projection") == "ortho")  // in world units; wide enough to show the triangle whole
            Projection = glm::ortho(-2.0f * aspect, 2.0f * aspect, -2.0f, 2.0f, 0.1f, 100.0f);

        // Camera matrix
        glm::mat4 View = glm::lookAt(
            glm::vec3(4, 3, 3),  // Camera is at (4,3,3), in World Space
            glm::vec3(0, 0, 0),  // and looks at the origin
            app.knobOn("upside-down") ? glm::vec3(0, -1, 0) : glm::vec3(0, 1, 0)  // Head is up
        );

        // Model matrix : an identity matrix (model will be at the origin), or the exercise's
        // translate/rotate/scale. T*R*S scales first, then rotates, then translates; S*R*T
        // translates first, so the rotation and the scale move the triangle's centre too.
        glm::mat4 Model = glm::mat4(1.0f);
        if (app.knob("model") == "trs") Model = TranslationMatrix * RotationMatrix * ScalingMatrix;
        if (app.knob("model") == "srt") Model = ScalingMatrix * RotationMatrix * TranslationMatrix;

        // Our ModelViewProjection : multiplication of our 3 matrices (the other way around).
        glm::mat4 MVP = Projection * View * Model;

        glUseProgram(programID);

        // Send our transformation to the currently bound shader, in the "MVP" uniform
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);

        // 1st attribute buffer : vertices
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);

        // Draw the triangle !
        glDrawArrays(GL_TRIANGLES, 0, 3);

        glDisableVertexAttribArray(0);
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteProgram(programID);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
