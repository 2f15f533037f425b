#include "particles_gpu.hpp"

#include <algorithm>

#include "common/shader.hpp"

namespace ogl {

std::string GpuParticleSystem::make(const ParticleSettings& settings, const char* shaderFile) {
    destroy();
    spawner_ = ParticleSpawner(settings);
    gravity_ = settings.gravity;
    max_ = std::max(settings.maxParticles, 1);
    shaderFile_ = shaderFile;
    // The plain step now (a broken file fails here); a collision's variant when first asked for.
    if (!program(false, false)) return "cannot build " + shaderFile_;
    // Every slot starts dead: life -1, size 0.
    std::vector<GLfloat> dead(size_t(max_) * 8, 0.0f);
    for (size_t i = 0; i < size_t(max_); ++i) dead[i * 8 + 7] = -1.0f;
    GLint lessonVertexArray = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lessonVertexArray);
    glGenBuffers(2, state_);
    glGenVertexArrays(2, vertexArrays_);
    for (int i = 0; i < 2; ++i) {
        glBindBuffer(GL_ARRAY_BUFFER, state_[i]);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(dead.size() * sizeof(GLfloat)), dead.data(), GL_DYNAMIC_COPY);
        // Vertex array i reads buffer i: the step from i writes into the other one.
        glBindVertexArray(vertexArrays_[i]);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, kStride, (void*)0);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kStride, (void*)(4 * sizeof(GLfloat)));
    }
    glBindVertexArray(GLuint(lessonVertexArray));
    glGenBuffers(1, &color_);
    glBindBuffer(GL_ARRAY_BUFFER, color_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(max_) * 4, nullptr, GL_DYNAMIC_DRAW);
    return "";
}

void GpuParticleSystem::destroy() {
    glDeleteProgram(program_);
    glDeleteProgram(collideProgram_);
    glDeleteProgram(planesProgram_);
    collideProgram_ = planesProgram_ = 0;
    glDeleteBuffers(2, state_);
    glDeleteBuffers(1, &color_);
    glDeleteVertexArrays(2, vertexArrays_);
    program_ = 0, state_[0] = state_[1] = color_ = 0, vertexArrays_[0] = vertexArrays_[1] = 0;
    max_ = head_ = count_ = current_ = 0;
    batches_.clear();
}

GLuint GpuParticleSystem::program(bool depth, bool planes) {
    GLuint& made = depth ? collideProgram_ : planes ? planesProgram_ : program_;
    if (!made)
        made = LoadTransformFeedbackShader(shaderFile_.c_str(), {"outPositionSize", "outSpeedLife"},
                                           {{"COLLIDE_DEPTH", depth}, {"COLLIDE_PLANES", !depth && planes}});
    return made;
}

std::string GpuParticleSystem::simulate(double dt, const DepthCollision* collision, const PlaneCollision* planes) {
    if (planes && planes->boxes->size() > 8) return "--sim gpu collides with 8 boxes at most";
    const GLuint program = this->program(collision != nullptr, planes != nullptr);
    if (!program) return "cannot build " + shaderFile_;
    // Spawn: the ring's next slots, new particles written into the buffer the step reads. A full
    // ring drops the rest, as ParticleSystem does.
    int n = std::min(spawner_.due(dt), max_ - count_);
    if (n > 0) {
        std::vector<GLfloat> state(size_t(n) * 8);
        std::vector<GLubyte> colors(size_t(n) * 4);
        for (int i = 0; i < n; ++i) {
            Particle p = spawner_.next();
            GLfloat* s = &state[size_t(i) * 8];
            s[0] = p.pos.x, s[1] = p.pos.y, s[2] = p.pos.z, s[3] = p.size;
            s[4] = p.speed.x, s[5] = p.speed.y, s[6] = p.speed.z, s[7] = p.life;
            GLubyte* c = &colors[size_t(i) * 4];
            c[0] = p.r, c[1] = p.g, c[2] = p.b, c[3] = p.a;
        }
        // The slots [head_, head_ + n) of the ring: in one piece, or two when they wrap.
        for (int done = 0; done < n;) {
            int slot = (head_ + done) % max_, run = std::min(n - done, max_ - slot);
            glBindBuffer(GL_ARRAY_BUFFER, state_[current_]);
            glBufferSubData(GL_ARRAY_BUFFER, GLintptr(slot) * kStride, GLsizeiptr(run) * kStride,
                            &state[size_t(done) * 8]);
            glBindBuffer(GL_ARRAY_BUFFER, color_);
            glBufferSubData(GL_ARRAY_BUFFER, GLintptr(slot) * 4, GLsizeiptr(run) * 4, &colors[size_t(done) * 4]);
            done += run;
        }
        head_ = (head_ + n) % max_;
        count_ += n;
        spawned_ += uint64_t(n);
        batches_.push_back({n, kParticleLife});
    }
    // Step: ParticleSystem's clamp, and its ageing of each batch (the shader's life -= dt, in the
    // same float), so that the oldest batches that die now leave the live runs.
    const float delta = dt > 0 ? float(std::min(dt, kParticleMaxStep)) : 0.0f;
    for (Batch& b : batches_) b.life -= delta;
    while (!batches_.empty() && !(batches_.front().life > 0.0f)) {
        count_ -= batches_.front().count;
        batches_.pop_front();
    }
    GLint lessonVertexArray = 0, lessonProgram = 0;  // put back after the step, as they were
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lessonVertexArray);
    glGetIntegerv(GL_CURRENT_PROGRAM, &lessonProgram);
    glUseProgram(program);
    glUniform1f(glGetUniformLocation(program, "dt"), delta);
    glUniform1f(glGetUniformLocation(program, "gravity"), gravity_);
    if (collision) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, collision->depthTexture);
        glActiveTexture(GL_TEXTURE0);
        glUniform1i(glGetUniformLocation(program, "sceneDepth"), 1);
        glUniformMatrix4fv(glGetUniformLocation(program, "VP"), 1, GL_FALSE, &collision->viewProjection[0][0]);
        glm::mat4 inverse = glm::inverse(collision->viewProjection);
        glUniformMatrix4fv(glGetUniformLocation(program, "inverseVP"), 1, GL_FALSE, &inverse[0][0]);
        glUniform1f(glGetUniformLocation(program, "restitution"), collision->restitution);
    } else if (planes) {
        std::vector<glm::vec3> mins, maxs;
        for (const ParticleCollider& b : *planes->boxes) mins.push_back(b.min), maxs.push_back(b.max);
        glUniform1i(glGetUniformLocation(program, "BoxCount"), GLint(planes->boxes->size()));
        if (!mins.empty()) {
            glUniform3fv(glGetUniformLocation(program, "BoxMin"), GLsizei(mins.size()), &mins[0][0]);
            glUniform3fv(glGetUniformLocation(program, "BoxMax"), GLsizei(maxs.size()), &maxs[0][0]);
        }
        glUniform1f(glGetUniformLocation(program, "restitution"), planes->restitution);
    }
    glBindVertexArray(vertexArrays_[current_]);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, state_[1 - current_]);
    glEnable(GL_RASTERIZER_DISCARD);  // nothing is drawn: the vertices go to the other buffer
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, max_);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindVertexArray(GLuint(lessonVertexArray));
    glUseProgram(GLuint(lessonProgram));
    current_ = 1 - current_;
    return "";
}

std::vector<GpuParticleSystem::Run> GpuParticleSystem::liveRuns() const {
    if (count_ == 0) return {};
    int first = ((head_ - count_) % max_ + max_) % max_;
    if (first + count_ <= max_) return {{first, count_}};
    return {{first, max_ - first}, {0, count_ - (max_ - first)}};
}

std::vector<glm::vec4> GpuParticleSystem::readPositions() const {
    std::vector<glm::vec4> out;
    glBindBuffer(GL_ARRAY_BUFFER, state_[current_]);
    for (Run r : liveRuns()) {
        std::vector<GLfloat> data(size_t(r.count) * 8);
        glGetBufferSubData(GL_ARRAY_BUFFER, GLintptr(r.first) * kStride, GLsizeiptr(r.count) * kStride, data.data());
        for (int i = 0; i < r.count; ++i)
            out.push_back(glm::vec4(data[size_t(i) * 8], data[size_t(i) * 8 + 1], data[size_t(i) * 8 + 2],
                                    data[size_t(i) * 8 + 3]));
    }
    return out;
}

}  // namespace ogl
